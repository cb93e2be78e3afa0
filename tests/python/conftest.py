"""Shared fixtures for the Python suite: where the worlds, the examples and the swarmbox program are.
Run by ctest (PYTHONPATH=build/python, SWARMBOX_BINARY set), or by hand:
    PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/python
"""
import os
import pathlib
import re
import subprocess
import sys

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(SOURCE / "examples" / "python"))


def world_path(name):
    return str(SOURCE / "worlds" / name)


@pytest.fixture
def binary():
    path = os.environ.get("SWARMBOX_BINARY", str(SOURCE / "build" / "swarmbox"))
    if not os.path.exists(path):
        pytest.skip("no swarmbox program at " + path)
    return path


def word_sizes(pdf):
    """Each word of the PDF and its type size in points (pdftotext -bbox-layout): the height of a
    word reading across, the width of one reading up (a y axis's title); a line of several letters
    reads the way it is longer, a lone letter is as tall as its larger side."""
    html = subprocess.run(["pdftotext", "-bbox-layout", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout
    box = "".join(rf' {side}="([\d.]+)"' for side in ("xMin", "yMin", "xMax", "yMax"))
    sizes = []
    for line in re.finditer(r"<line" + box + r">(.*?)</line>", html, re.S):
        lw, lh = float(line.group(3)) - float(line.group(1)), float(line.group(4)) - float(line.group(2))
        words = re.findall(r"<word" + box + r">([^<]*)</word>", line.group(5))
        letters = sum(len(w[4]) for w in words)
        for x0, y0, x1, y1, text in words:
            w, h = float(x1) - float(x0), float(y1) - float(y0)
            sizes.append((text, max(w, h) if letters == 1 else (w if lh > lw else h)))
    return sizes
