"""Figures laid out for paper: --size in inches and --context paper make a PDF that a LaTeX
\\includegraphics[width=\\columnwidth] prints at its own size, its type at 7 pt (read back with
poppler's pdftotext -bbox)."""
import re
import shutil
import struct
import subprocess

import pytest

from conftest import world_path


def word_sizes(pdf):
    """Each word of the PDF with its type size in points, and the page's size (pdftotext -bbox-layout).
    A word's box is as tall as its type reading across and as wide reading up (a y axis's title):
    a line of several characters reads the way it is longer, a single character is as tall as its
    larger side."""
    html = subprocess.run([shutil.which("pdftotext"), "-bbox-layout", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout
    page = re.search(r'<page width="([\d.]+)" height="([\d.]+)"', html)
    number = r'="([\d.]+)"'
    box = r'xMin' + number + r' yMin' + number + r' xMax' + number + r' yMax' + number
    words = []
    for line in re.finditer(r'<line ' + box + r'>(.*?)</line>', html, re.S):
        lw, lh = float(line.group(3)) - float(line.group(1)), float(line.group(4)) - float(line.group(2))
        inside = re.findall(r'<word ' + box + r'>([^<]*)</word>', line.group(5))
        letters = sum(len(w[4]) for w in inside)
        for x0, y0, x1, y1, text in inside:
            w, h = float(x1) - float(x0), float(y1) - float(y0)
            size = max(w, h) if letters == 1 else (w if lh > lw else h)
            words.append((text, size))
    return (float(page.group(1)), float(page.group(2))), words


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
        (width, height), words = word_sizes(pdf)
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
