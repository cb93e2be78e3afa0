"""Shared fixtures for the Python suite: where the worlds, the examples and the swarmbox program are.
Run by ctest (PYTHONPATH=build/python, SWARMBOX_BINARY set), or by hand:
    PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/python
"""
import os
import pathlib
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
