"""sim.pairs(rho): each pair closer than rho once (i < j), the search's own buffers, distances on
request; a law over it equals the same law over sim.neighbors."""
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from scipy.spatial import cKDTree

import swarmbox as sb

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "python"))
import flocking  # noqa: E402


def flock(n):
    return sb.load_world(str(ROOT / "worlds" / "flocking_swarm_10000.yaml"),
                         set={"physics": "euler", "robots[0].count": n, "time.duration": 0.05})


@pytest.mark.parametrize("n", [1000, 10000])  # one part, and the workers' parts
def test_pairs_are_the_k_d_trees_pairs_once_each_with_exact_distances(n):
    sim = sb.Simulation(flock(n))
    rho = sim.world.network["rho"]
    i, j, d = sim.pairs(rho, distances=True)
    assert i.dtype == np.int64 and j.dtype == np.int64 and d.dtype == np.float64
    assert np.all(i < j)
    tree = cKDTree(sim.positions).query_pairs(rho, output_type="ndarray")
    assert sorted(zip(i.tolist(), j.tolist())) == sorted(map(tuple, tree.tolist()))
    p = sim.positions
    dx, dy = p[j, 0] - p[i, 0], p[j, 1] - p[i, 1]
    assert np.array_equal(d, np.sqrt(dx * dx + dy * dy))  # bit for bit
    assert len(sim.pairs(rho)) == 2


def test_pairs_are_views_of_fresh_buffers_each_call():
    sim = sb.Simulation(flock(1000))
    i, j = sim.pairs(1.7)
    assert not i.flags.owndata and i.base is not None  # the search's buffer, not a copy
    before = (i.copy(), j.copy())
    sim.pairs(0.5)  # a later call does not write into arrays the caller holds
    sim.step()
    assert np.array_equal(i, before[0]) and np.array_equal(j, before[1])
    with pytest.raises(ValueError):
        sim.pairs(0.0)
    far = sb.Simulation(flock(1000)).pairs(1e-9, distances=True)
    assert all(a.size == 0 for a in far)


def test_a_law_over_pairs_is_the_law_over_neighbour_rows():
    world = flock(2000)
    sim = sb.Simulation(world)
    for _ in range(3):
        rows, pairs = flocking.flocking(sim), flocking.flocking_over_pairs(sim)
        assert np.max(np.abs(rows - pairs)) < 1e-12
        sim.step(pairs)
    # a law given to run() sees pairs too: at step 0, the Simulation's own
    seen = []

    def law(view):
        seen.append(view.pairs(1.7)[0].size)
        return flocking.flocking_over_pairs(view)

    sb.Simulation(world).run(controller=law)
    assert seen[0] == sb.Simulation(world).pairs(1.7)[0].size > 100


def test_the_pairs_order_is_the_same_on_one_and_three_threads():
    script = ("import sys, swarmbox as sb, numpy as np; "
              f"w = sb.load_world({str(ROOT / 'worlds' / 'flocking_swarm_10000.yaml')!r}, "
              "set={'physics': 'euler'}); i, j, d = sb.Simulation(w).pairs(1.7, distances=True); "
              "sys.stdout.buffer.write(i.tobytes() + j.tobytes() + d.tobytes())")
    outputs = [subprocess.run([sys.executable, "-c", script], check=True, capture_output=True,
                              env={**os.environ, "SWARMBOX_THREADS": str(t)}).stdout for t in (1, 3)]
    assert len(outputs[0]) > 0 and outputs[0] == outputs[1]
