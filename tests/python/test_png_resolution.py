"""Figures state their resolution: every PNG a run writes carries a pHYs chunk of 100 dpi
(matplotlib's default), placed after IHDR, with a valid CRC, so documents size them as figures."""
import struct
import subprocess
import zlib

import pytest

from conftest import world_path



def chunks(png):
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    at, found = 8, []
    while at < len(data):
        (size,) = struct.unpack(">I", data[at:at + 4])
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + size]
        (crc,) = struct.unpack(">I", data[at + 8 + size:at + 12 + size])
        assert zlib.crc32(kind + body) == crc, (png.name, kind)
        found.append((kind, body))
        at += 12 + size
    return found


def test_every_figure_of_a_run_says_100_dpi(tmp_path, binary):
    out = tmp_path / "run"
    subprocess.run([binary, "run", world_path("consensus_graph_path.yaml"), "--out", str(out), "-q"],
                   check=True)
    figures = sorted(out.glob("*.png"))
    assert len(figures) >= 3
    for png in figures:
        found = chunks(png)
        kinds = [kind for kind, _ in found]
        assert kinds[:2] == [b"IHDR", b"pHYs"] and kinds[-1] == b"IEND"
        x, y, unit = struct.unpack(">IIB", dict(found)[b"pHYs"])
        assert (x, y, unit) == (3937, 3937, 1)  # pixels per metre: 100 dpi
    pil = pytest.importorskip("PIL.Image")
    with pil.open(figures[0]) as image:
        assert [round(d) for d in image.info["dpi"]] == [100, 100]
