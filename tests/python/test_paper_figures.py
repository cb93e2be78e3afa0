"""Figures laid out for paper: --size in inches and --context paper make a PDF that a LaTeX
\\includegraphics[width=\\columnwidth] prints at its own size, its type at 7 pt (read back with
poppler's pdftotext -bbox)."""
import re
import shutil
import struct
import subprocess

import pytest

from conftest import word_sizes, world_path


def page_size(pdf):
    """The page's width and height in points."""
    html = subprocess.run([shutil.which("pdftotext"), "-bbox", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout
    page = re.search(r'<page width="([\d.]+)" height="([\d.]+)"', html)
    return float(page.group(1)), float(page.group(2))


@pytest.mark.parametrize("world", ["consensus_all_to_all_5.yaml", "unicycle_two_obstacles.yaml"])
def test_a_column_wide_paper_pdf_prints_its_type_at_seven_points(tmp_path, binary, world):
    if not shutil.which("pdftotext"):
        pytest.skip("pdftotext (Debian poppler-utils) reads the words back")
    out = tmp_path / "run"
    subprocess.run([binary, "run", world_path(world), "--size", "3.35x2.2in", "--dpi", "300", "--context", "paper",
                    "--pdf", "-q", "--out", str(out)], check=True)
    pdfs = sorted(out.glob("*.pdf"))
    assert len(pdfs) >= 4
    for pdf in pdfs:
        (width, height), words = page_size(pdf), word_sizes(pdf)
        # \includegraphics[width=\columnwidth] of it prints at its own size: 3.35 × 2.2 in
        assert width == pytest.approx(3.35 * 72, abs=0.5) and height == pytest.approx(2.2 * 72, abs=0.5), pdf.name
        assert len(words) > 10, pdf.name
        # a 7 pt glyph box is about 7 pt tall; none smaller than 6 pt, none of the screen's 9-14 pt sizes gone wild
        small = [(w, round(h, 2)) for w, h in words if h < 6.0]
        assert not small, (pdf.name, small[:5])
        assert max(h for _, h in words) < 13, pdf.name
    # the PNG beside it has the inches' pixels at the dpi
    png = (out / "trajectories.png").read_bytes()
    assert struct.unpack(">II", png[16:24]) == (1006, 660)


def test_python_outputs_take_inches_and_the_paper_context(tmp_path):
    if not shutil.which("pdftotext"):
        pytest.skip("pdftotext (Debian poppler-utils) reads the words back")
    import swarmbox as sb
    world = sb.load_world(world_path("consensus_graph_path.yaml"), set={"time.duration": 2})
    # the dpi may come after the size: inches make pixels at the dpi, whatever the order
    sim = sb.Simulation(world, outputs={"size": "3.35x2.2in", "context": "paper", "dpi": 200, "pdf": True})
    sim.run()
    sim.write_outputs(str(tmp_path / "run"))
    png = (tmp_path / "run" / "positions.png").read_bytes()
    assert struct.unpack(">II", png[16:24]) == (670, 440)
    words = word_sizes(tmp_path / "run" / "positions.pdf")
    assert words and min(h for _, h in words) >= 6.0
    assert max(h for _, h in words) < 13
    with pytest.raises(ValueError, match="paper, notebook or talk"):
        sb.Simulation(world, outputs={"context": "poster"})
