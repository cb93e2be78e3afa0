"""The Python module's promises: numpy views without copies, the loop's K + 1 steps, the CLI's
errors as exceptions, run() writing what swarmbox run writes, neighbour rows from the grid."""
import filecmp
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import swarmbox as sb
from conftest import world_path

FREE = """name: free robots
time: {dt: 0.1, duration: 1}
physics: euler
robots:
  - {model: single_integrator, count: 4, position: {uniform: {min: [0, 0], max: [5, 5]}}}
"""


def test_state_views_share_memory_follow_the_run_and_are_read_only():
    sim = sb.Simulation(sb.load_world(world_path("flocking_r1r2r3_5.yaml")))
    p, v = sim.positions, sim.velocities
    assert p.shape == (5, 2) and v.shape == (5, 2) and p.dtype == np.float64
    assert sim.headings.shape == (5,) and sim.speeds.shape == (5,)
    assert np.shares_memory(p, sim.positions)  # the same buffer every time: no copy
    before = p.copy()
    sim.step()
    assert not np.array_equal(p, before)  # the view follows the state
    with pytest.raises(ValueError):
        p[0, 0] = 1.0
    assert sim.t == pytest.approx(sim.dt) and sim.step_index == 1 and sim.n == 5


def test_a_run_takes_k_plus_one_steps_and_then_refuses_more():
    world = sb.world_from_yaml(FREE)
    sim = sb.Simulation(world)
    calls = 0
    while not sim.done:
        sim.step(np.ones((4, 2)))
        calls += 1
    assert calls == world.steps + 1 == sim.steps + 1
    assert sim.t == pytest.approx(1.0)
    with pytest.raises(RuntimeError, match="over"):
        sim.step(np.ones((4, 2)))


def test_a_world_without_controller_needs_the_callers_controls():
    sim = sb.Simulation(sb.world_from_yaml(FREE))
    with pytest.raises(RuntimeError, match="step\\(u\\)"):
        sim.step()
    with pytest.raises(ValueError, match=r"expected \(4, 2\)"):
        sim.step(np.zeros((3, 2)))
    start = sim.positions.copy()
    sim.step([[1, 0], [0, 1], [1, 1], [0, 0]])  # any array-like
    assert np.allclose(sim.positions - start, 0.1 * np.array([[1, 0], [0, 1], [1, 1], [0, 0]]))


def test_world_errors_carry_file_line_column_and_key():
    with pytest.raises(sb.WorldError) as e:
        sb.world_from_yaml("name: x\ntime: {dt: 0.1, duration: 1}\nrobots:\n  - {model: unicycle, radius: -1, "
                           "position: [0, 0]}\n", source="mine.yaml")
    assert (e.value.file, e.value.line, e.value.column, e.value.key) == ("mine.yaml", 4, 31, "robots[0].radius")
    assert str(e.value) == "mine.yaml:4:31: robots[0].radius: must be ≥ 0, got -1"
    assert isinstance(e.value, ValueError)
    with pytest.raises(sb.WorldError, match="physics: must be one of box2d | euler"):
        sb.load_world(world_path("unicycle_point_obstacle.yaml"), set={"physics": "eulr"})


def test_set_overrides_keys_like_the_command_line():
    w = sb.load_world(world_path("unicycle_circular_obstacle.yaml"),
                      set={"physics": "euler", "obstacles[0].center": [3, 4.5], "controller.beta": 2,
                           "robots[0].heading": np.float64(0.5)})
    assert w.physics == "euler"
    assert w.obstacles[0]["center"] == (3.0, 4.5)
    assert w.controller["beta"] == 2.0


def test_a_nan_from_the_users_controller_stops_the_run_naming_step_and_robot(tmp_path):
    sim = sb.Simulation(sb.world_from_yaml(FREE))

    def law(s):
        u = np.zeros((s.n, 2))
        if s.step_index == 3:
            u[2, 1] = np.inf
        return u

    with pytest.raises(sb.NumericalBlowUp, match="step 3.*robot 2") as e:
        sim.run(controller=law, out=str(tmp_path / "out"))
    assert (e.value.step, e.value.robot) == (3, 2)
    assert not (tmp_path / "out").exists()  # nothing written


def test_run_writes_the_bytes_swarmbox_run_writes(tmp_path, binary):
    world_file = world_path("unicycle_point_obstacle.yaml")
    subprocess.run([binary, "run", world_file, "--out", str(tmp_path / "cli"), "-q", "--every", "10"], check=True,
                   capture_output=True)
    summary = sb.Simulation(sb.load_world(world_file)).run(out=str(tmp_path / "py"), every=10)
    names = sorted(os.listdir(tmp_path / "cli"))
    assert sorted(os.listdir(tmp_path / "py")) == names
    _, mismatch, errors = filecmp.cmpfiles(tmp_path / "cli", tmp_path / "py", names, shallow=False)
    assert mismatch == [] and errors == []
    assert summary["goal"]["reached"] is True
    assert summary["controller_params"]["goal"] == [6, 6]


def test_a_python_controller_run_matches_the_builtin_and_writes_video(tmp_path):
    world = sb.load_world(world_path("consensus_graph_cycle.yaml"), set={"time.duration": 2})
    builtin = sb.Simulation(world).run()
    mine = sb.Simulation(world).run(controller=lambda s: s.controls(), out=str(tmp_path), video=True, fps=10,
                                    size=(320, 240), plots=False)
    # the same analysis; the world's law did not drive it, so its prediction is labelled for comparison
    assert "for comparison" in mine["consensus"]["predicted"].pop("for_comparison")
    assert mine["consensus"] == builtin["consensus"]
    assert (tmp_path / "video.mp4").stat().st_size > 1000
    assert sorted(os.listdir(tmp_path)) == [".swarmbox-folder", "metrics.csv", "report.html", "robots.csv",
                                            "summary.json", "trajectory.csv", "video.mp4", "world.yaml"]


def test_outputs_must_be_asked_for_before_the_run_begins(tmp_path):
    sim = sb.Simulation(sb.load_world(world_path("single_integrator_point_obstacle.yaml")))
    sim.step()
    with pytest.raises(RuntimeError, match="outputs=True"):
        sim.run(out=str(tmp_path))
    recorded = sb.Simulation(sb.load_world(world_path("single_integrator_point_obstacle.yaml")), outputs=True)
    recorded.run()
    written = recorded.write_outputs(str(tmp_path / "later"))
    assert os.path.exists(written["trajectory"]) and len(written["figures"]) == 4
    with pytest.raises(ValueError, match="frames"):
        recorded.write_outputs(str(tmp_path / "video"), video=True)


def test_neighbors_are_the_grids_sorted_rows_of_pairs_strictly_within_rho():
    sim = sb.Simulation(sb.load_world(world_path("flocking_swarm_1000.yaml")))
    rho = 1.7
    indptr, indices = sim.neighbors(rho)
    p = sim.positions
    d = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2)
    np.fill_diagonal(d, np.inf)
    assert indptr.shape == (sim.n + 1,) and indptr[-1] == indices.size
    for i in range(sim.n):
        assert indices[indptr[i]:indptr[i + 1]].tolist() == np.flatnonzero(d[i] < rho).tolist()
    assert indices.size > 5 * sim.n


def test_summary_so_far_and_world_properties():
    world = sb.load_world(world_path("consensus_graph_path.yaml"))
    assert world.n == 4 and world.models == ["single_integrator"] * 4
    assert world.network == {"type": "graph", "directed": False}
    assert world.adjacency().tolist() == [[0, 1, 0, 0], [1, 0, 1, 0], [0, 1, 0, 1], [0, 0, 1, 0]]
    sim = sb.Simulation(world)
    for _ in range(10):
        sim.step()
    s = sim.summary()
    assert s["controller"] == "consensus" and s["robots"]["list"][0]["final"]["x"] == sim.positions[0, 0]


def test_ctrl_c_interrupts_a_long_run():
    world = sb.load_world(world_path("flocking_swarm_1000.yaml"), set={"time.duration": 1000})
    sim = sb.Simulation(world)
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    timer.join()
    assert 0 < sim.step_index < world.steps and not sim.done
