"""Python laws from the command line (issue 19, part 2): `--plugin laws.py` runs the file in the
swarmbox program's embedded interpreter, whose registered laws the world names. Each example law
gives the same bytes (a) from Python through its world file, (b) from `swarmbox run`, (c) in a
sweep's run folder and (d) under `mpirun -n 2`; a law's exception is that run's error."""
import ast
import filecmp
import os
import shutil
import subprocess

import pytest

import consensus  # noqa: F401  (registers the laws (a) runs in this process)
import flocking  # noqa: F401
import potential_field  # noqa: F401
import swarmbox as sb
from conftest import SOURCE, world_path

EXAMPLES = SOURCE / "examples" / "python"
CASES = [  # the world, the file registering its law, a key the sweep varies
    ("consensus_path.yaml", "consensus.py", "controller.gain=0.5,2", {"time.duration": 3}),
    ("flocking_radius.yaml", "flocking.py", "controller.gamma=0.2,0.5", {"time.duration": 2}),
    ("unicycle_point_obstacle.yaml", "potential_field.py", "controller.k2=5,10", {"time.duration": 4}),
]
SAME_FILES = ["trajectory.csv", "summary.json", "world.yaml", "metrics.csv"]


def sets(overrides):
    return [a for k, v in overrides.items() for a in ("--set", f"{k}={v}")]


def program(binary, *args, check=True):
    done = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
    if check:
        assert done.returncode == 0, done.stderr
    return done


def same(a, b):
    for name in SAME_FILES:
        if (a / name).exists() or (b / name).exists():
            assert filecmp.cmp(a / name, b / name, shallow=False), name


@pytest.mark.parametrize("world,laws,vary,overrides", CASES)
def test_an_example_law_gives_the_same_bytes_from_python_the_program_a_sweep_and_mpirun(
        binary, tmp_path, world, laws, vary, overrides):
    world_file, laws_file = EXAMPLES / world, EXAMPLES / laws
    key, values = vary.split("=")
    first = ast.literal_eval(values.split(",")[0])  # a number, as Python gives it (a str would be a string)
    # (a) from Python, through the world file
    sb.Simulation(sb.load_world(str(world_file), set={**overrides, key: first})).run(out=str(tmp_path / "a"))
    # (b) the program
    program(binary, "run", world_file, "--plugin", laws_file, *sets({**overrides, key: first}), "--out",
            tmp_path / "b", "-q")
    same(tmp_path / "a", tmp_path / "b")
    # (c) a sweep: its first run folder is that run
    program(binary, "sweep", world_file, "--plugin", laws_file, *sets(overrides), "--vary", vary, "--out",
            tmp_path / "c", "-q")
    run_folder = next(p for p in (tmp_path / "c").iterdir() if p.name.startswith("0_"))
    for name in ("trajectory.csv", "metrics.csv"):
        if (tmp_path / "b" / name).exists():
            assert filecmp.cmp(tmp_path / "b" / name, run_folder / name, shallow=False), name
    # (d) under mpirun: the serial study's files
    mpirun = shutil.which("mpirun")
    if mpirun is None:
        pytest.skip("no mpirun")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_btl_vader_single_copy_mechanism="none")
    done = subprocess.run([mpirun, "--oversubscribe", "--allow-run-as-root", "-n", "2", binary, "sweep",
                           str(world_file), "--plugin", str(laws_file), *sets(overrides), "--vary", vary, "--out",
                           str(tmp_path / "d"), "-q"], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    comparison = filecmp.dircmp(tmp_path / "c", tmp_path / "d", ignore=["sweep_timing.csv"])
    assert not comparison.diff_files and not comparison.left_only and not comparison.right_only
    for sub in comparison.common_dirs:
        assert not filecmp.dircmp(tmp_path / "c" / sub, tmp_path / "d" / sub).diff_files


LAWS = '''import numpy as np
import swarmbox as sb

def explodes(p):
    at = p.integer("at", 3)
    def law(sim):
        if sim.step_index >= at:
            raise ZeroDivisionError("my law divided by zero")
        return np.zeros((sim.n, 2))
    return law

def collide(p):
    speed = p.number("speed", 1.0)
    return lambda sim: np.array([[1.0, 0.0], [-1.0, 0.0]]) * speed

sb.register_controller("explodes", explodes)
sb.register_controller("collide", collide)
'''

TWO = """name: two robots
time: {dt: 0.01, duration: 2}
physics: euler
robots:
  - {model: single_integrator, radius: 0.1, position: [[0, 0], [1, 0]]}
controller: {type: collide, speed: 1}
"""


def test_a_python_laws_failures_are_the_runs_errors_and_the_plugins_its_own(binary, tmp_path):
    laws = tmp_path / "laws.py"
    laws.write_text(LAWS)
    world = world_path("consensus_graph_path.yaml")
    done = program(binary, "run", world, "--plugin", laws, "--set", "controller={type: explodes}", "--out",
                   tmp_path / "out", "-q", check=False)
    assert done.returncode == 1
    assert "the 'explodes' controller (Python) raised ZeroDivisionError: my law divided by zero" in done.stderr
    assert f"{laws}(8): law" in done.stderr  # the traceback
    assert not (tmp_path / "out").exists()
    # in a sweep: that run's row, the study goes on
    program(binary, "sweep", world, "--plugin", laws, "--set", "controller={type: explodes}", "--set",
            "time.duration=0.5", "--vary", "controller.at=5,100000", "--out", tmp_path / "study", "-q")
    rows = (tmp_path / "study" / "sweep.csv").read_text().splitlines()
    assert len(rows) == 3 and "ZeroDivisionError" in rows[1] and "ZeroDivisionError" not in rows[2]
    # --fail-on-collision judges a Python law as any other
    (tmp_path / "two.yaml").write_text(TWO)
    done = program(binary, "run", tmp_path / "two.yaml", "--plugin", laws, "--fail-on-collision", "--out",
                   tmp_path / "two", "-q", check=False)
    assert done.returncode == 3 and "--fail-on-collision" in done.stderr
    # a file that raises while it loads is bad input, with its traceback; one given twice runs once
    (tmp_path / "broken.py").write_text("import swarmbox as sb\nraise RuntimeError('not today')\n")
    done = program(binary, "check", world, "--plugin", tmp_path / "broken.py", check=False)
    assert done.returncode == 2 and "not today" in done.stderr and "broken.py" in done.stderr
    done = program(binary, "check", world, "--plugin", laws, "--plugin", laws)
    assert "registered no new controller" in done.stderr
    done = program(binary, "check", world, "--plugin", tmp_path / "missing.py", check=False)
    assert done.returncode == 2 and "no such file" in done.stderr
