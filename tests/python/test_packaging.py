"""The package's pure-Python parts that pip installs (issue 24): signatures read from pybind11's
docstrings, runs shown in notebooks (_repr_html_, display), `python -m swarmbox`, and the build
backend's wheel writer. scripts/python_packaging_test.sh checks the installed wheel itself."""
import base64
import hashlib
import inspect
import os
import pathlib
import stat
import subprocess
import sys
import zipfile

import pytest

import swarmbox as sb
from conftest import SOURCE, world_path
from swarmbox import _notebook, _program, _signatures

sys.path.insert(0, str(SOURCE / "python" / "build_backend"))
from swarmbox_build import editable, wheel  # noqa: E402


def short_world():
    return sb.load_world(world_path("consensus_graph_path.yaml"), set={"time.duration": 15})


def test_the_extensions_functions_have_real_signatures_and_docstrings():
    run = inspect.signature(sb.Simulation.run)
    assert list(run.parameters) == ["self", "controller", "out", "record", "kwargs"]
    assert run.parameters["record"].default is False and run.parameters["out"].default is None
    assert list(inspect.signature(sb.Simulation).parameters) == ["world", "outputs", "record"]
    # a str or any os.PathLike (pathlib.Path)
    assert str(inspect.signature(sb.load_world)) == "(path: 'os.PathLike', set: 'object' = None) -> 'World'"
    assert "Steps to the end" in sb.Simulation.run.__doc__ and "->" not in sb.Simulation.run.__doc__[:20]
    for cls in (sb.Simulation, sb.World, sb.ControllerParams, sb.LawView):
        for name, member in vars(cls).items():
            if not name.startswith("_") and callable(member):
                assert member.__doc__, f"{cls.__name__}.{name}"
                inspect.signature(member)


def test_a_wrapped_method_still_behaves_as_the_extensions():
    sim = sb.Simulation(short_world())
    sim.step()
    assert sim.step_index == 1
    with pytest.raises(TypeError):
        sim.run(every=2)  # output options without out=: the extension's own TypeError


@pytest.mark.parametrize("doc,expected", [
    ("f(x: int, y: float = 1.5, *args, **kwargs) -> str\n\ntext", "(x: 'int', y: 'float' = 1.5, *args, **kwargs) -> 'str'"),
    ("f(self: swarmbox._swarmbox.World, a: List[int], /) -> None", "(self, a: 'List[int]', /) -> 'None'"),
    ("f(p: object = <swarmbox._swarmbox.World object at 0x1>) -> None", None),  # not Python: no signature
    ("no signature here", None),
])
def test_signatures_parse_pybind11s_first_docstring_line(doc, expected):
    parsed = _signatures.parse(doc)
    assert (str(parsed[0]) if parsed else None) == expected


def test_run_returns_a_summary_that_shows_its_verdicts_figures_and_video(tmp_path):
    sim = sb.Simulation(short_world())
    summary = sim.run(out=tmp_path / "run", video=True, fps=5, size="160x120")
    assert isinstance(summary, dict) and summary["expectations"]["passed"]
    assert summary.folder == tmp_path / "run"
    page = summary._repr_html_()
    assert "passed: consensus within 15 s" in page and "collisions: 0" in page
    assert page.count("<img src='data:image/png;base64,") == len(list((tmp_path / "run").glob("*.png"))) > 0
    assert "<video controls" in page and "data:video/mp4;base64," in page
    assert "report.html" in page
    assert sim._repr_html_().endswith(page) and "done" in sim._repr_html_()


def test_a_simulation_not_yet_done_shows_where_it_is():
    sim = sb.Simulation(short_world())
    assert "step 0 of 1500" in sim._repr_html_() and "<img" not in sim._repr_html_()


def test_figures_are_linked_instead_of_embedded_on_request(tmp_path, monkeypatch):
    sb.Simulation(short_world()).run(out=tmp_path / "run")
    monkeypatch.chdir(tmp_path)
    page = _notebook.run_html(None, tmp_path / "run", embed=False)
    assert "<img src='run/trajectories.png'" in page and "data:" not in page


def test_display_prints_the_verdicts_and_files_outside_a_notebook(tmp_path, capsys):
    sim = sb.Simulation(short_world())
    sim.run(out=tmp_path / "run")
    sb.display(tmp_path / "run")
    text = capsys.readouterr().out
    assert "passed: consensus within 15 s" in text and str(tmp_path / "run" / "trajectories.png") in text
    sb.display(sim)  # the folder it wrote is remembered
    assert "trajectories.png" in capsys.readouterr().out
    with pytest.raises(FileNotFoundError, match="not a run's folder"):
        sb.display(tmp_path)


def test_a_failed_check_shows_as_failed():
    summary = _notebook.RunSummary({"expectations": {"checks": [{"check": "c", "passed": False, "message": "m"}]}})
    assert "color:#a00'>FAILED: c: m" in summary._repr_html_()


def test_python_m_swarmbox_runs_the_program_with_its_exit_status(tmp_path):
    if _program.program() is None:
        pytest.skip("no swarmbox program beside this package")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))  # this swarmbox
    done = subprocess.run([sys.executable, "-m", "swarmbox", "--version"], capture_output=True, text=True, env=env)
    assert done.returncode == 0 and done.stdout.strip() == f"swarmbox {sb.__version__}"
    done = subprocess.run([sys.executable, "-m", "swarmbox", "check", str(tmp_path / "none.yaml")],
                          capture_output=True, text=True, env=env)
    assert done.returncode == 2 and "none.yaml" in done.stderr


def test_a_wheels_program_is_given_the_package_on_pythonpath(tmp_path, monkeypatch):
    program = tmp_path / "site" / "swarmbox" / "bin" / "swarmbox"
    program.parent.mkdir(parents=True)
    (program.parent.parent / "__init__.py").write_text("")
    monkeypatch.setenv("PYTHONPATH", "/elsewhere")
    assert _program.environment(program)["PYTHONPATH"] == f"{tmp_path / 'site'}{os.pathsep}/elsewhere"
    assert _program.environment(tmp_path / "build" / "swarmbox")["PYTHONPATH"] == "/elsewhere"


def test_the_wheel_writer_records_every_file_with_its_hash_and_mode(tmp_path):
    root = tmp_path / "root"
    (root / "swarmbox" / "bin").mkdir(parents=True)
    (root / "swarmbox" / "__init__.py").write_text("x = 1\n")
    (root / "swarmbox" / "bin" / "swarmbox").write_text("#!/bin/sh\n")
    (root / "swarmbox" / "bin" / "swarmbox").chmod(0o755)
    project = {"name": "swarmbox", "description": "d", "dependencies": ["numpy"], "scripts": {"swarmbox": "m:f"}}
    wheel.write_dist_info(root, "swarmbox", "1.2.3", wheel.metadata(project, "1.2.3", ""), wheel.entry_points(project))
    name = wheel.pack(root, tmp_path, "swarmbox", "1.2.3")
    assert name == f"swarmbox-1.2.3-{wheel.tag()}.whl" and wheel.tag().startswith(f"cp{sys.version_info[0]}")
    z = zipfile.ZipFile(tmp_path / name)
    assert z.namelist()[-1] == "swarmbox-1.2.3.dist-info/RECORD"
    rows = [r.split(",") for r in z.read("swarmbox-1.2.3.dist-info/RECORD").decode().splitlines()]
    assert {r[0] for r in rows} == set(z.namelist())
    for path, digest, size in rows:
        if digest:
            data = z.read(path)
            assert digest == "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
            assert int(size) == len(data)
    assert stat.S_IMODE(z.getinfo("swarmbox/bin/swarmbox").external_attr >> 16) == 0o755
    assert "Requires-Dist: numpy" in z.read("swarmbox-1.2.3.dist-info/METADATA").decode()
    assert z.read("swarmbox-1.2.3.dist-info/entry_points.txt").decode() == "[console_scripts]\nswarmbox = m:f\n"


def test_the_editable_finder_serves_the_sources_and_the_build_trees_extension(tmp_path):
    source, build = tmp_path / "src" / "swarmbox", tmp_path / "build" / "swarmbox"
    source.mkdir(parents=True)
    build.mkdir(parents=True)
    (source / "__init__.py").write_text("from . import ext\n")
    (build / "ext.py").write_text("where = 'build'\n")
    editable.write(tmp_path, source, build)
    assert (tmp_path / "_swarmbox_editable.pth").read_text() == "import _swarmbox_editable\n"
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import _swarmbox_editable, swarmbox; "
            "print(swarmbox.__file__, swarmbox.ext.where)")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    done = subprocess.run([sys.executable, "-c", code, str(tmp_path)], capture_output=True, text=True, env=env,
                          cwd=tmp_path, check=True)
    assert done.stdout.split() == [str(source / "__init__.py"), "build"]
