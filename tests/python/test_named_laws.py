"""Laws written in Python, registered by name (issue 19, part 1): a world file names them like a
built-in law, their keys are read and checked as a C++ plugin's are, and the run needs no
controller= argument. The examples' named laws drive the lab's worlds exactly as the built-in laws."""
import json

import numpy as np
import pytest

import consensus  # noqa: F401  (registers sum_consensus and laplacian_consensus)
import flocking  # noqa: F401  (registers student_flocking)
import potential_field  # noqa: F401  (registers student_potential_field)
import swarmbox as sb
from conftest import SOURCE, world_path

EXAMPLES = SOURCE / "examples" / "python"

PATH = """name: pursuit on a path
time: {dt: 0.01, duration: 0.5}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    position: [[0, 0], [4, 1], [3, 5], [-1, 3]]
controller:
  type: pursuit
  k: 2
"""


@pytest.fixture
def pursuit():
    def factory(p):
        k = p.number("k", 1.0)
        return lambda sim: k * (np.roll(sim.positions, -1, axis=0) - sim.positions)

    sb.register_controller("pursuit", factory)
    yield factory
    sb.unregister_controller("pursuit")


@pytest.mark.parametrize("mine,builtin,overrides", [
    ("consensus_path.yaml", "consensus_graph_path.yaml", {}),
    ("flocking_radius.yaml", "flocking_radius.yaml", {"physics": "euler", "time.duration": 5}),
    ("unicycle_point_obstacle.yaml", "unicycle_point_obstacle.yaml", {"physics": "euler", "time.duration": 15}),
])
def test_the_examples_named_laws_run_from_their_world_files_as_the_builtin_laws(mine, builtin, overrides):
    world = sb.load_world(str(EXAMPLES / mine), set=overrides)
    assert world.controller["type"] in sb.registered_controllers()
    student, reference = sb.Simulation(world), sb.Simulation(sb.load_world(world_path(builtin), set=overrides))
    student.run()  # no controller=: the world names the law
    reference.run()
    assert student.summary()["controller"] == world.controller["type"]
    assert np.max(np.abs(student.positions - reference.positions)) < 1e-12
    assert np.max(np.abs(student.velocities - reference.velocities)) < 1e-12


def test_a_python_law_gets_its_keys_through_the_same_getters_and_errors(pursuit, tmp_path):
    sim = sb.Simulation(sb.world_from_yaml(PATH))
    sim.run()
    u = 2 * (np.roll(sim.positions, -1, axis=0) - sim.positions)
    assert np.allclose(sim.controls(), u)
    # an unknown key: refused with the nearest one, at its line and column
    path = tmp_path / "typo.yaml"
    path.write_text(PATH.replace("  k: 2", "  kk: 2"))
    with pytest.raises(sb.WorldError) as e:
        sb.load_world(str(path))
    assert e.value.line == 10 and e.value.key == "controller.kk" and "did you mean 'k'" in str(e.value)
    # a check of the law's own, located at its key
    def checked(p):
        if p.number("k", 1.0) <= 0:
            p.fail("k", "must be > 0")
        return lambda sim: np.zeros((sim.n, 2))
    sb.register_controller("checked", checked)
    try:
        path.write_text(PATH.replace("type: pursuit", "type: checked").replace("k: 2", "k: -1"))
        with pytest.raises(sb.WorldError) as e:
            sb.load_world(str(path))
        assert (e.value.file, e.value.line, e.value.key) == (str(path), 10, "controller.k")
        assert "must be > 0" in str(e.value)
    finally:
        sb.unregister_controller("checked")


def test_every_getter_reads_its_kind():
    seen = {}

    def factory(p):
        seen.update(type=p.type, goal=p.point("goal"), gains=p.numbers("gains"), steps=p.integer("steps", 4),
                    label=p.text("label", "none"), mode=p.choice("mode", ["fast", "slow"]),
                    verbose=p.flag("verbose", False), has=p.has("gains"), fallback=p.point("origin", (1.0, 2.0)))
        return lambda sim: np.zeros((sim.n, 2))

    sb.register_controller("every_kind", factory)
    try:
        sb.world_from_yaml(PATH.replace("type: pursuit\n  k: 2", "type: every_kind\n  goal: [3, 4]\n  gains: [1, 2.5]\n"
                                        "  mode: slow\n  verbose: true"))
        assert seen == {"type": "every_kind", "goal": (3.0, 4.0), "gains": [1.0, 2.5], "steps": 4, "label": "none",
                        "mode": "slow", "verbose": True, "has": True, "fallback": (1.0, 2.0)}
        with pytest.raises(sb.WorldError, match="did you mean 'slow'"):
            sb.world_from_yaml(PATH.replace("type: pursuit\n  k: 2", "type: every_kind\n  goal: [3, 4]\n"
                                            "  gains: [1]\n  mode: slwo"))
    finally:
        sb.unregister_controller("every_kind")


def test_a_law_may_be_an_object_and_its_exceptions_stop_the_run_as_they_are(pursuit):
    class Stops:
        def __init__(self, p):
            self.at = p.integer("at", 3)

        def compute(self, sim):
            if sim.step_index == self.at:
                raise KeyError("no such robot")
            return np.zeros((sim.n, 2))

    sb.register_controller("stops", Stops)
    try:
        sim = sb.Simulation(sb.world_from_yaml(PATH.replace("type: pursuit\n  k: 2", "type: stops\n  at: 5")))
        with pytest.raises(KeyError, match="no such robot"):
            sim.run()
        assert sim.step_index == 5
    finally:
        sb.unregister_controller("stops")
    # controls of the wrong shape name the law and the shape
    sb.register_controller("wrong_shape", lambda p: (lambda sim: np.zeros((sim.n, 3))))
    try:
        with pytest.raises(RuntimeError, match=r"'wrong_shape' controller returned .*\(4, 3\)"):
            sb.Simulation(sb.world_from_yaml(PATH.replace("type: pursuit\n  k: 2", "type: wrong_shape"))).step()
    finally:
        sb.unregister_controller("wrong_shape")


def test_the_view_a_law_sees_is_the_runs_state_and_closes_after_the_call(pursuit):
    kept = []

    def factory(p):
        def law(sim):
            kept.append(sim)
            assert sim.positions.shape == (sim.n, 2) and sim.headings.shape == (sim.n,)
            assert sim.world.n == 4 and sim.dt == 0.01 and sim.steps == 50
            indptr, indices = sim.neighbors(5.0)
            assert indptr.shape == (5,)
            return np.zeros((sim.n, 2))
        return law

    sb.register_controller("viewer", factory)
    try:
        sim = sb.Simulation(sb.world_from_yaml(PATH.replace("type: pursuit\n  k: 2", "type: viewer")))
        sim.step()
        with pytest.raises(Exception, match="only valid while the law computes"):
            kept[0].positions
    finally:
        sb.unregister_controller("viewer")


def test_a_name_is_registered_once_unless_replaced(pursuit):
    with pytest.raises(ValueError, match="registered already.*replace=True"):
        sb.register_controller("pursuit", pursuit)
    with pytest.raises(ValueError, match="is built in"):
        sb.register_controller("consensus", pursuit)
    with pytest.raises(ValueError, match="identifier"):
        sb.register_controller("my law", pursuit)
    with pytest.raises(TypeError):
        sb.register_controller("not_callable", 42)
    sb.register_controller("pursuit", lambda p: (p.number("k"), lambda sim: np.zeros((sim.n, 2)))[1], replace=True)
    sim = sb.Simulation(sb.world_from_yaml(PATH))
    sim.run()
    assert np.allclose(sim.positions, [[0, 0], [4, 1], [3, 5], [-1, 3]])


def test_a_python_law_writes_every_output_under_its_own_name(pursuit, tmp_path):
    summary = sb.Simulation(sb.world_from_yaml(PATH)).run(out=str(tmp_path / "run"))
    assert summary["controller"] == "pursuit"
    on_disk = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert on_disk["controller"] == "pursuit" and on_disk["controller_params"]["k"] == 2
    assert (tmp_path / "run" / "trajectories.png").exists()


def zeros(sim):
    return np.zeros((sim.n, 2))


def test_a_world_driven_by_another_law_says_so_and_claims_nothing_of_its_own(tmp_path):
    # before: run(controller=f) on a flocking world kept "flocking: α 1 · β 0.5" in the subtitles and
    # summary, as if the world's law had run
    world = sb.load_world(world_path("flocking_radius.yaml"), set={"time.duration": 2, "physics": "euler"})
    summary = sb.Simulation(world).run(controller=zeros, out=str(tmp_path / "run"))
    assert summary["controller"] == "python: zeros" and summary["controller_params"] is None
    assert summary["world_controller"]["type"] == "flocking" and summary["world_controller"]["used"] is False
    assert "the world's flocking law was not used" in summary["world_controller"]["note"]
    assert summary["flocking"]["time_aligned"] is None  # zero accelerations align nothing
    report = (tmp_path / "run" / "report.html").read_text()
    assert "python: zeros" in report and "flocking law was not used" in report
    assert "α 1" not in report
    # a loop of step(u) is the caller's controls
    sim = sb.Simulation(sb.load_world(world_path("consensus_graph_path.yaml"), set={"time.duration": 0.1}))
    while not sim.done:
        sim.step(np.zeros((sim.n, 2)))
    assert sim.summary()["controller"] == "caller's controls"
    # the world's own law, driven as a world says: nothing changes
    assert sb.Simulation(world).run()["controller"] == "flocking"


def test_compare_draws_a_python_law_against_the_builtin_law(binary, tmp_path):
    # before: "cannot compare runs of different kinds: ... a none run"
    import subprocess
    overrides = {"time.duration": 3}
    sb.Simulation(sb.load_world(world_path("consensus_graph_path.yaml"), set=overrides)).run(
        out=str(tmp_path / "builtin"))
    sb.Simulation(sb.load_world(world_path("consensus_graph_path.yaml"), set=overrides)).run(
        controller=consensus.laplacian_form, out=str(tmp_path / "mine"))
    sb.Simulation(sb.load_world(str(EXAMPLES / "consensus_path.yaml"), set=overrides)).run(
        out=str(tmp_path / "named"))
    done = subprocess.run([binary, "compare", str(tmp_path / "builtin"), str(tmp_path / "mine"), str(tmp_path / "named"),
                           "--plugin", str(EXAMPLES / "consensus.py"), "--out", str(tmp_path / "cmp")],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    summary = json.loads((tmp_path / "cmp" / "summary.json").read_text())
    assert summary["comparison"]["kind"] == "mixed"
    assert [r["controller"] for r in summary["comparison"]["runs"]] == [
        "consensus", "python: laplacian_form", "laplacian_consensus"]
    assert summary["comparison"]["runs"][1]["label"] == "mine (python: laplacian_form)"
    for name in ("compare_trajectories.png", "compare_positions.png", "compare_velocities.png"):
        assert (tmp_path / "cmp" / name).stat().st_size > 1000
    # the two runs that carry the consensus analysis share its disagreement figure
    done = subprocess.run([binary, "compare", str(tmp_path / "builtin"), str(tmp_path / "mine"), "--out",
                           str(tmp_path / "cmp2")], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "cmp2" / "compare_disagreement.png").exists()


def test_history_in_memory_is_the_runs_trajectory_and_load_run_reads_it_back(tmp_path):
    world = sb.load_world(world_path("flocking_r1r2r3_5.yaml"), set={"time.duration": 1, "physics": "euler"})
    sim = sb.Simulation(world, record=True)
    sim.run(out=str(tmp_path / "run"))
    h = sim.history()
    assert h["positions"].shape == (world.steps + 1, 5, 2) and h["headings"].shape == (world.steps + 1, 5)
    assert np.array_equal(h["positions"][-1], sim.positions) and np.array_equal(h["velocities"][-1], sim.velocities)
    disk = sb.load_run(tmp_path / "run")
    for key in ("positions", "velocities", "headings", "controls"):
        assert np.array_equal(disk[key], h[key]), key  # shortest round-trip numbers: the same doubles
    assert np.allclose(disk["t"], h["t"], atol=1e-12) and list(disk["step"]) == list(range(world.steps + 1))
    assert disk["summary"]["controller"] == "flocking" and "velocity_disagreement" in disk["metrics"]
    # asked for late, or never: said so
    late = sb.Simulation(world)
    late.step()
    with pytest.raises(RuntimeError, match="record"):
        late.run(record=True)
    with pytest.raises(RuntimeError, match="nothing recorded"):
        sb.Simulation(world).history()
    # a history too big for the memory is refused up front
    with pytest.raises(ValueError, match="record=True keeps every state"):
        sb.Simulation(sb.load_world(world_path("flocking_swarm_10000.yaml"), set={"time.duration": 100000}),
                      record=True)
