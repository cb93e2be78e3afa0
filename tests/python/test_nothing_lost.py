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


def _trajectory_rows(folder):
    lines = (folder / "trajectory.csv").read_text().splitlines()
    return lines[0], [line.split(",") for line in lines[1:]]


def _write_rows(folder, header, rows):
    (folder / "trajectory.csv").write_text("\n".join([header] + [",".join(r) for r in rows]) + "\n")


def _broken_csv_runs(good, tmp_path):
    """Copies of a 3-robot run whose trajectory.csv is wrong in one way each: name -> folder."""
    import shutil

    def copy(name, edit):
        folder = tmp_path / name
        shutil.copytree(good, folder)
        header, rows = _trajectory_rows(folder)
        rows = edit(rows)
        if rows is not None:
            _write_rows(folder, header, rows)
        return folder

    def swap(i, j):
        def edit(rows):
            rows[i], rows[j] = rows[j], rows[i]
            return rows
        return edit

    def column(c, value, only=None):
        def edit(rows):
            for k, r in enumerate(rows):
                if only is None or k == only:
                    r[c] = value
            return rows
        return edit

    def device(rows):
        (tmp_path / "devzero" / "trajectory.csv").unlink()
        (tmp_path / "devzero" / "trajectory.csv").symlink_to("/dev/zero")

    def long_line(rows):
        with open(tmp_path / "long" / "trajectory.csv", "a") as f:
            f.write("1" * (1 << 20))

    return {
        "swapped": copy("swapped", swap(3, 4)),
        "swapped_late": copy("swapped_late", swap(31, 32)),
        "step_twice": copy("step_twice", lambda r: r[:6] + r[3:6] + r[6:]),
        "step_backwards": copy("step_backwards", lambda r: r[3:6] + r[:3] + r[6:]),
        "robot_zeros": copy("robot_zeros", column(2, "0")),
        "robot_half": copy("robot_half", column(2, "0.5", only=30)),
        "time_backwards": copy("time_backwards", lambda r: [x if x[0] != "7" else x[:1] + ["0.1"] + x[2:] for x in r]),
        "nan_x": copy("nan_x", column(3, "nan", only=7)),
        "inf_v": copy("inf_v", column(6, "inf", only=40)),
        "devzero": copy("devzero", device),
        "long": copy("long", long_line),
    }


def test_load_run_refuses_what_compare_refuses_and_reads_bounded(binary, tmp_path):
    # before: sb.load_run read every one of these (shapes (22, 3, 2), (63, 1, 2), ...) and hung
    # on /dev/zero until memory ran out; compare took a step written twice, rows backwards
    # (a division by zero) and a robot index of 0.5 as robot 0
    import subprocess

    world = sb.load_world(world_path("consensus_all_to_all_5.yaml"),
                          set={"robots": [{"model": "single_integrator", "position": [x, y]}
                                          for x, y in ((0, 0), (1, 0), (0, 1))], "time.duration": 2})
    sb.Simulation(world).run(out=str(tmp_path / "good"))
    good = sb.load_run(tmp_path / "good")
    assert good["positions"].shape == (world.steps + 1, 3, 2)
    for name, folder in _broken_csv_runs(tmp_path / "good", tmp_path).items():
        started = time.monotonic()
        with pytest.raises(ValueError, match="trajectory.csv"):
            sb.load_run(folder)
        assert time.monotonic() - started < 10, name
        done = subprocess.run([binary, "compare", str(tmp_path / "good"), str(folder), "--out", str(tmp_path / "cmp"),
                               "--quiet"], capture_output=True, text=True, timeout=60)
        assert done.returncode == 2 and "trajectory.csv" in done.stderr, (name, done.stderr)
        assert not (tmp_path / "cmp").exists()


def test_load_run_refuses_an_hdf5_trajectory_compare_refuses(binary, tmp_path):
    # before: a t shorter than position and a step written twice were read as they were
    import shutil
    import subprocess

    import numpy as np

    h5py = pytest.importorskip("h5py")
    world = sb.load_world(world_path("consensus_all_to_all_5.yaml"), set={"time.duration": 2})
    sb.Simulation(world, outputs={"format": "hdf5", "plots": False}).run(out=str(tmp_path / "good"))
    assert sb.load_run(tmp_path / "good")["t"].shape == (world.steps + 1,)

    def short_t(f):
        t = f["t"][:-3]
        del f["t"]
        f["t"] = t

    def step_twice(f):
        s = f["step"][:]
        s[3] = s[2]
        f["step"][:] = s

    def fewer_robots(f):
        p = f["position"][:, :2, :]
        del f["position"]
        f["position"] = p

    def robots_attribute(f):
        f.attrs["robots"] = np.int64(4)

    def nan_position(f):
        p = f["position"][:]
        p[5, 1, 0] = np.nan
        f["position"][:] = p

    edits = {"short_t": short_t, "step_twice": step_twice, "fewer_robots": fewer_robots,
             "robots_attribute": robots_attribute}
    for name, edit in edits.items():
        folder = tmp_path / name
        shutil.copytree(tmp_path / "good", folder)
        with h5py.File(folder / "trajectory.h5", "r+") as f:
            edit(f)
        with pytest.raises(ValueError, match="trajectory.h5"):
            sb.load_run(folder)
        done = subprocess.run([binary, "compare", str(tmp_path / "good"), str(folder), "--out", str(tmp_path / "cmp"),
                               "--quiet"], capture_output=True, text=True, timeout=60)
        assert done.returncode == 2 and "trajectory.h5" in done.stderr, (name, done.stderr)

    # a NaN in an HDF5 row load_run reads (compare reads only the rows it draws)
    folder = tmp_path / "nan_position"
    shutil.copytree(tmp_path / "good", folder)
    with h5py.File(folder / "trajectory.h5", "r+") as f:
        nan_position(f)
    with pytest.raises(ValueError, match="not finite"):
        sb.load_run(folder)


def test_an_out_path_is_read_before_the_run(tmp_path):
    # before: run(out=b"o") ran to the end, wrote o/, then raised TypeError in pathlib
    world = sb.load_world(world_path("consensus_graph_path.yaml"), set={"time.duration": 1})
    done = sb.Simulation(world).run(out=os.fsencode(str(tmp_path / "bytes")))
    assert done.folder == tmp_path / "bytes" and (tmp_path / "bytes" / "summary.json").exists()
    sim = sb.Simulation(world)
    with pytest.raises(TypeError, match="os.PathLike"):
        sim.run(out=5)
    assert not sim.done
    assert not (tmp_path / "5").exists()


def test_python_paths_and_messages_are_pythons(tmp_path):
    # before: load_world(pathlib.Path) was a TypeError; write_outputs() without a record named the
    # C++ API ("construct the Simulation with OutputOptions (or call record_outputs() ...)")
    import pathlib

    path = pathlib.Path(world_path("consensus_graph_path.yaml"))
    world = sb.load_world(path, set={"time.duration": 1})
    assert world.steps == 100
    rows = sb.sweep(path, vary={"controller.gain": [1, 2]}, set={"time.duration": 1})
    assert len(rows) == 2
    sim = sb.Simulation(world)
    sim.run()
    with pytest.raises(RuntimeError, match=r"outputs=True") as e:
        sim.write_outputs(tmp_path / "o")
    assert "OutputOptions" not in str(e.value) and "record_outputs" not in str(e.value)


def test_load_run_checks_both_trajectories_where_there_are_two(tmp_path):
    # before: with trajectory.h5 beside it, a corrupted trajectory.csv (which compare reads) was ignored
    pytest.importorskip("h5py")
    world = sb.load_world(world_path("consensus_all_to_all_5.yaml"), set={"time.duration": 1})
    sb.Simulation(world, outputs={"format": ["csv", "hdf5"], "plots": False}).run(out=str(tmp_path / "both"))
    header, rows = _trajectory_rows(tmp_path / "both")
    rows[3], rows[4] = rows[4], rows[3]
    _write_rows(tmp_path / "both", header, rows)
    with pytest.raises(ValueError, match="trajectory.csv"):
        sb.load_run(tmp_path / "both")


def test_a_law_that_changes_directory_moves_no_output(tmp_path, monkeypatch):
    # before: run(out="rel") was resolved after the run, in the directory the law had moved to
    (tmp_path / "here").mkdir()
    (tmp_path / "elsewhere").mkdir()
    monkeypatch.chdir(tmp_path / "here")
    world = sb.load_world(world_path("consensus_graph_path.yaml"), set={"time.duration": 0.1})

    def wandering(sim):
        os.chdir(tmp_path / "elsewhere")
        return -sim.positions

    sb.Simulation(world).run(controller=wandering, out="rel", plots=False)
    assert (tmp_path / "here" / "rel" / "summary.json").exists()
    assert not (tmp_path / "elsewhere" / "rel").exists()
