"""Figures for papers and print: --pdf writes each figure as a vector PDF from the same drawing
calls as its PNG (checked by rendering it back with poppler's pdftoppm), and a run with a video or
frames keeps filmstrip.png, six frames with their times."""
import shutil
import subprocess

import numpy as np
import pytest

from conftest import world_path

Image = pytest.importorskip("PIL.Image")


def gray(path):
    return np.asarray(Image.open(path).convert("L"), dtype=float)


def near(mask, other, reach=2):
    """The share of mask's pixels with a pixel of `other` within `reach` pixels."""
    grown = other.copy()
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            grown |= np.roll(np.roll(other, dy, axis=0), dx, axis=1)
    return (mask & grown).sum() / max(1, mask.sum())


def test_pdf_figures_render_back_as_their_pngs(tmp_path, binary):
    pdftoppm = shutil.which("pdftoppm")
    if not pdftoppm:
        pytest.skip("pdftoppm (Debian poppler-utils) renders the PDFs back")
    out = tmp_path / "run"
    subprocess.run([binary, "run", world_path("consensus_graph_path.yaml"), "--size", "640x360", "--pdf", "-q",
                    "--out", str(out)], check=True)
    names = [p.stem for p in out.glob("*.png")]
    assert {"trajectories", "positions", "velocities", "disagreement"} <= set(names)
    for name in names:
        pdf = out / f"{name}.pdf"
        assert pdf.read_bytes()[:5] == b"%PDF-"
        # 640 × 360 px at the figure's 100 dpi: 6.4 × 3.6 in, drawn back at 100 dpi
        subprocess.run([pdftoppm, "-r", "100", "-png", "-singlefile", str(pdf), str(tmp_path / name)], check=True)
        png, back = gray(out / f"{name}.png"), gray(tmp_path / f"{name}.png")
        assert back.shape == png.shape
        assert np.abs(png - back).mean() < 8  # of 255: the same picture, anti-aliased by another rasterizer
        # every stroke and glyph of one within 2 px of the other's (measured: 0.89-0.99; a missing
        # legend or axis title drops it below 0.8); Cairo's small text is a little darker
        ink, ink_back = png < 128, back < 128
        assert near(ink, ink_back) > 0.85 and near(ink_back, ink) > 0.85, name
    # the same run, the same bytes (no creation date in the PDF)
    again = tmp_path / "again"
    subprocess.run([binary, "run", world_path("consensus_graph_path.yaml"), "--size", "640x360", "--pdf", "-q",
                    "--out", str(again)], check=True)
    for name in names:
        assert (again / f"{name}.pdf").read_bytes() == (out / f"{name}.pdf").read_bytes()


def test_a_run_with_a_video_keeps_a_filmstrip_of_six_frames_and_their_times(tmp_path, binary):
    out = tmp_path / "run"
    subprocess.run([binary, "run", world_path("consensus_graph_path.yaml"), "--size", "640x360", "--video",
                    "--fps", "5", "-q", "--out", str(out)], check=True)
    strip = Image.open(out / "filmstrip.png")
    assert strip.size[0] == 640 and strip.info["dpi"] == pytest.approx((100, 100), abs=0.01)
    g = np.asarray(strip.convert("L"), dtype=float)
    # a 3 × 2 grid: every cell holds a frame (robots drawn on the frame's background) and a time above it
    h, w = g.shape
    for row in range(2):
        for col in range(3):
            cell = g[row * h // 2:(row + 1) * h // 2, col * w // 3:(col + 1) * w // 3]
            assert (cell < 200).mean() > 0.001
    assert "filmstrip.png" in (out / "report.html").read_text()

