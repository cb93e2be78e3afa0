"""Figures that print: at --dpi D a figure is laid out for its size in inches (width / D) and drawn
at its pixels, so its text keeps its size in points whatever --size and --dpi; the PNG says D."""
import subprocess

import numpy as np
import pytest

from conftest import world_path

Image = pytest.importorskip("PIL.Image")


def figure(tmp_path, binary, size, dpi, name="positions.png"):
    out = tmp_path / f"{size}_{dpi}"
    subprocess.run([binary, "run", world_path("consensus_graph_path.yaml"), "--size", size, "--dpi", str(dpi),
                    "-q", "--out", str(out)], check=True)
    image = Image.open(out / name)
    return image, np.asarray(image.convert("L"), dtype=float)


def x_tick_label_height(gray, dpi):
    """The ink height [px] of the bottom axis' tick labels: the rows with text between the lowest
    spine and the axis title (6 to 26 points-at-100-dpi below it)."""
    scale = dpi / 100.0
    h, w = gray.shape
    dark = gray < 110
    spine_rows = [y for y in range(h) if dark[y, int(0.2 * w):int(0.8 * w)].mean() > 0.9]
    spine = max(spine_rows)
    band = range(spine + int(6 * scale), spine + int(26 * scale))
    inked = [y for y in band if dark[y, int(0.1 * w):int(0.95 * w)].any()]
    return max(inked) - min(inked) + 1


def test_tick_labels_keep_their_physical_size_at_any_size_and_dpi(tmp_path, binary):
    small, small_gray = figure(tmp_path, binary, "640x360", 100)
    big, big_gray = figure(tmp_path, binary, "1920x1080", 100)
    print_ready, print_gray = figure(tmp_path, binary, "1920x1080", 300)
    assert small.info["dpi"] == pytest.approx((100, 100), abs=0.01)
    assert print_ready.info["dpi"] == pytest.approx((300, 300), abs=0.01)
    h_small, h_big, h_print = (x_tick_label_height(g, d) for g, d in
                               ((small_gray, 100), (big_gray, 100), (print_gray, 300)))
    # the same dpi: the same pixels, whatever the size; matplotlib's 10 pt digits are about 10 px high at 100 dpi
    assert 7 <= h_small <= 12
    assert abs(h_big - h_small) <= 1
    # 3× the dpi: 3× the pixels, the same inches
    assert h_print / 300 == pytest.approx(h_small / 100, rel=0.12)


def test_a_figure_too_small_for_its_text_at_its_dpi_is_refused_before_the_run(tmp_path, binary):
    result = subprocess.run([binary, "run", world_path("consensus_graph_path.yaml"), "--size", "640x360",
                             "--dpi", "300", "--out", str(tmp_path / "no")], capture_output=True, text=True)
    assert result.returncode == 2
    assert "at least 960x540" in result.stderr
    assert not (tmp_path / "no").exists()


def test_python_outputs_take_the_dpi_and_font_scale(tmp_path):
    import swarmbox as sb
    world = sb.load_world(world_path("consensus_graph_path.yaml"), set={"time.duration": 2})
    sim = sb.Simulation(world, outputs={"size": (1280, 720), "dpi": 200, "font_scale": 1.5})
    sim.run()
    sim.write_outputs(str(tmp_path / "run"))
    image = Image.open(tmp_path / "run" / "positions.png")
    assert image.size == (1280, 720) and image.info["dpi"] == pytest.approx((200, 200), abs=0.01)
    with pytest.raises(ValueError, match="too small for its text"):  # before the run, not after it
        sb.Simulation(world, outputs={"size": (640, 360), "dpi": 300})
