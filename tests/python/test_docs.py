"""docs/python.md's opening example and its notebook-style session run as written."""
import os
import re
import subprocess
import sys

from conftest import SOURCE


def test_the_python_docs_example_runs(tmp_path):
    text = (SOURCE / "docs" / "python.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    (tmp_path / "worlds").symlink_to(SOURCE / "worlds")
    (tmp_path / "example.py").write_text(code)
    done = subprocess.run([sys.executable, "example.py"], cwd=tmp_path, capture_output=True, text=True,
                          env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    assert "per second, predicted" in done.stdout
    assert (tmp_path / "renders" / "mine" / "video.mp4").stat().st_size > 1000


def test_the_notebook_style_session_runs(tmp_path):
    text = (SOURCE / "docs" / "python.md").read_text()
    session = text[text.index("## A session, notebook style"):]
    code = re.search(r"```python\n(.*?)```", session, re.S).group(1)
    (tmp_path / "session.py").write_text(code)
    done = subprocess.run([sys.executable, "session.py"], cwd=tmp_path, capture_output=True, text=True,
                          env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert "for comparison" in lines[0] and len(lines) == 4
    assert lines[3].startswith("k = 2: rate")
    assert (tmp_path / "renders" / "rendezvous_k" / "sweep.png").exists()
