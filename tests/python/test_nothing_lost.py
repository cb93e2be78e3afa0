"""Nothing lost from Python (issue 20): one Simulation is one thread's at a time, different ones run
in parallel, Ctrl-C stops the writing of outputs, and a world that is not UTF-8 is a WorldError.
Each test says what it did on the main before the fix."""
import os
import signal
import threading
import time

import pytest

import swarmbox as sb
from conftest import world_path


def test_one_simulation_stepped_from_two_threads_is_refused_not_corrupted():
    # before: the GIL is released while C++ steps, so a second thread stepped the same run at once
    # (double free, SIGSEGV, or a wrong `done`)
    sim = sb.Simulation(sb.load_world(world_path("consensus_graph_path.yaml")))
    inside, release = threading.Event(), threading.Event()
    u = sim.controls()

    def slow_law(s):
        inside.set()
        release.wait(10)
        return u

    # the law runs inside step() on the worker: while it waits, the run belongs to the worker
    worker = threading.Thread(target=lambda: sim.run(controller=slow_law), daemon=True)
    worker.start()
    assert inside.wait(10)
    for call in (sim.step, sim.controls, sim.summary, lambda: sim.neighbors(1.0)):
        with pytest.raises(RuntimeError, match="in use by another thread"):
            call()
    release.set()
    worker.join(30)
    assert not worker.is_alive()
    assert sim.done and sim.step_index == sim.steps
    # the same thread may come back in: a law that asks for its neighbours inside run()
    other = sb.Simulation(sb.load_world(world_path("flocking_radius.yaml")))
    other.run(controller=lambda s: (s.neighbors(2.0), s.controls())[1])
    assert other.done


def test_different_simulations_run_in_parallel_with_the_gil_released():
    # a step of a large swarm is long; while one thread is inside it, this thread still runs Python
    world = sb.load_world(world_path("flocking_swarm_10000.yaml"), set={"robots[0].count": 100000})
    sim = sb.Simulation(world)
    inside_step = threading.Event()
    finished = threading.Event()

    def stepper():
        inside_step.set()
        sim.step()
        sim.step()
        finished.set()

    thread = threading.Thread(target=stepper)
    thread.start()
    inside_step.wait()
    ticks = 0
    while not finished.is_set():
        ticks += 1  # only possible while the other thread has let the GIL go
    thread.join()
    assert ticks > 1000


def test_ctrl_c_stops_write_outputs_within_a_second_and_leaves_the_folder_as_it_was(tmp_path):
    # before: the GIL was held for the whole write (20 s of video) and Ctrl-C waited for it
    world = sb.load_world(world_path("flocking_swarm_1000.yaml"), set={"time.duration": 20})
    sim = sb.Simulation(world, outputs={"video": True})
    sim.run()
    out = tmp_path / "out"
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.write_outputs(out)
    stopped = time.monotonic() - start
    timer.join()
    assert stopped < 0.5 + 1.5
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # no temporary folder left


def test_a_world_that_is_not_utf8_is_a_world_error_with_its_line(tmp_path):
    # before: Python raised UnicodeDecodeError from the world's text
    text = open(world_path("consensus_graph_path.yaml"), "rb").read()
    bad = text.replace(b"name: Consensus", b"name: Con\xffsensus", 1)
    path = tmp_path / "bad.yaml"
    path.write_bytes(bad)
    line = bad[: bad.index(b"\xff")].count(b"\n") + 1
    with pytest.raises(sb.WorldError) as e:
        sb.load_world(str(path))
    assert e.value.line == line and "UTF-8" in str(e.value)


def test_values_from_python_are_values_never_yaml_text(tmp_path):
    # before (issue 50): set={'name': 'run #1'} named the world "run"; 'leader: A' was refused as a
    # mapping; vary= of two labels with '#' ran two identical worlds
    world = world_path("consensus_graph_path.yaml")
    assert sb.load_world(world, set={"name": "run #1"}).name == "run #1"
    assert sb.load_world(world, set={"name": "leader: A"}).name == "leader: A"
    # YAML text only when asked for
    assert sb.load_world(world, set={"network": sb.Yaml("{type: complete}")}) is not None
    with pytest.raises(sb.WorldError, match="must be a number"):
        sb.load_world(world, set={"time.duration": "2"})  # a str is a string, not a number
    rows = sb.sweep(world, vary={"name": ["leader #1", "leader #2"]}, set={"time.duration": 1},
                    out=str(tmp_path / "s"))
    assert [r["label"] for r in rows] == ["leader #1", "leader #2"]
    names = sorted(sb.load_world(str(p / "world.yaml")).name for p in (tmp_path / "s").iterdir() if p.is_dir())
    assert names == ["leader #1", "leader #2"]


def test_a_sample_is_counted_once_from_python_too():
    # before (issue 50): seeds=[1, 1, 2] and vary= values spelled two ways ran one sample twice
    world = world_path("consensus_graph_path.yaml")
    with pytest.raises(ValueError, match="seed 1 is given twice"):
        sb.sweep(world, vary={"controller.gain": [1]}, seeds=[1, 1, 2], set={"time.duration": 1})
    with pytest.raises(sb.WorldError, match="is given twice"):
        sb.sweep(world, vary={"controller.gain": [1, 1.0]}, set={"time.duration": 1})
    with pytest.raises(sb.WorldError, match="the same world with the same seed"):
        sb.sweep(world, vary={"controller.gain": [1, sb.Yaml("(2-1)")]}, set={"time.duration": 1})
    with pytest.raises(sb.WorldError, match="the same world with the same seed"):
        sb.sweep(world, vary={"network": [{"type": "graph", "named": "path"}, {"named": "path", "type": "graph"}]},
                 set={"time.duration": 1})


def test_the_notebook_page_escapes_every_path(tmp_path):
    # before (issue 50): a folder's path went unescaped into src='...': a folder named
    # x' onerror='alert(1) ran script in the notebook
    from swarmbox import _notebook
    folder = tmp_path / "x' onerror='alert(1)"
    world = sb.load_world(world_path("consensus_graph_path.yaml"), set={"time.duration": 1})
    sb.Simulation(world).run(out=str(folder))
    for embed in (True, False):
        page = _notebook.run_html(None, folder, embed=embed)
        assert "onerror='alert" not in page and "<img src='" in page


def test_a_python_plugin_runs_in_the_python_swarmbox_was_built_with_and_shadows_no_module(tmp_path, binary):
    # before (issue 50): --plugin laws.py embedded whatever python3 came first on PATH (a pyenv 3.11
    # without numpy: "No module named 'numpy'"); a plugin named json.py replaced the json module
    import pathlib
    import subprocess
    import sys
    # another Python first on PATH, as a pyenv's is: a prefix with a standard library and no numpy
    # (Debian's dist-packages are added only for /usr); Python took its prefix from it
    prefix = tmp_path / "pyenv"
    (prefix / "bin").mkdir(parents=True)
    (prefix / "lib").mkdir()
    stdlib = pathlib.Path(f"/usr/lib/python{sys.version_info.major}.{sys.version_info.minor}")
    (prefix / "lib" / stdlib.name).symlink_to(stdlib)
    (prefix / "bin" / "python3").write_text("#!/bin/sh\nexit 3\n")
    (prefix / "bin" / "python3").chmod(0o755)
    env = dict(os.environ, PATH=f"{prefix / 'bin'}:{os.environ.get('PATH', '')}")
    examples = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"
    done = subprocess.run([binary, "run", examples / "consensus_path.yaml", "--plugin", examples / "consensus.py",
                           "--set", "time.duration=1", "--out", tmp_path / "o", "-q"],
                          env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "o" / "summary.json").exists()
    # a plugin named json.py: its laws register, and json stays the standard library's
    laws = (examples / "consensus.py").read_text().split("if __name__")[0]
    (tmp_path / "json.py").write_text(
        "import sys\nimport json as standard\n"
        "assert standard.__file__ != __file__, 'json.py shadowed json'\n"
        "assert sys.modules['json'] is standard\n" + laws)
    done = subprocess.run([binary, "run", examples / "consensus_path.yaml", "--plugin", tmp_path / "json.py",
                           "--set", "time.duration=1", "--out", tmp_path / "j", "-q"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
