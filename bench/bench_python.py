"""Benchmarks of the Python boundary, side by side in one run:

1. Flocking (R1 + R2 + R3, radius network) written in numpy, at N = 10,000: neighbours from
   swarmbox's grid (sim.neighbors, the example's law) against the same numpy law with
   scipy.spatial.cKDTree.query_pairs for the neighbours. Both drive sim.step(u).
2. The per-step cost of calling a Python controller: a no-op controller (returns zeros) against the
   same world stepped by its built-in controller (consensus with gain 0: zero controls, computed in
   C++), N = 100.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--steps S] [--rounds R]
"""
import argparse
import pathlib
import sys
import time

import numpy as np
from scipy.spatial import cKDTree

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples" / "python"))
import flocking  # noqa: E402  (the example's law, over sim.neighbors)
import swarmbox as sb  # noqa: E402


def flocking_kdtree(sim):
    """The example's law, with the neighbour pairs from a k-d tree instead of swarmbox's grid."""
    pairs = cKDTree(sim.positions).query_pairs(sim.world.network["rho"], output_type="ndarray")
    i = np.concatenate([pairs[:, 0], pairs[:, 1]])  # both directions: i hears j and j hears i
    j = np.concatenate([pairs[:, 1], pairs[:, 0]])
    return flocking.law_over_pairs(sim, i, j)


def flocking_kdtree_pairs(sim):
    """The law over each pair once, the pairs from a k-d tree instead of sim.pairs."""
    pairs = cKDTree(sim.positions).query_pairs(sim.world.network["rho"], output_type="ndarray")
    return flocking.law_over_unique_pairs(sim, pairs[:, 0], pairs[:, 1])


def seconds_per_step(world, steps, controller):
    """Wall time per step of `steps` steps driven by controller (None: the world's own)."""
    sim = sb.Simulation(world)
    for _ in range(3):  # warm caches and allocations
        sim.step() if controller is None else sim.step(controller(sim))
    start = time.perf_counter()
    for _ in range(steps):
        sim.step() if controller is None else sim.step(controller(sim))
    return (time.perf_counter() - start) / steps


def best_of(rounds, measure):
    return min(measure() for _ in range(rounds))


def flocking_benchmark(steps, rounds):
    world = sb.load_world(str(ROOT / "worlds" / "flocking_swarm_10000.yaml"),
                          set={"physics": "euler", "time.duration": 10})
    probe = sb.Simulation(world)
    difference = np.max(np.abs(flocking.flocking(probe) - flocking_kdtree(probe)))
    assert difference < 1e-12, difference  # the same law, whichever finds the neighbours
    rho = world.network["rho"]
    # a radius other than the network's, so that every call searches the grid (at the network's own
    # radius, a step's first call reuses the lists the run keeps for its metrics)
    neighbours_grid = best_of(rounds, lambda: timed(lambda: probe.neighbors(rho * (1 + 1e-9)), 20))
    neighbours_tree = best_of(rounds, lambda: timed(
        lambda: cKDTree(probe.positions).query_pairs(rho, output_type="ndarray"), 20))
    # interleave the two so that the machine's drift hits both alike
    grid = tree = float("inf")
    for _ in range(rounds):
        grid = min(grid, seconds_per_step(world, steps, flocking.flocking))
        tree = min(tree, seconds_per_step(world, steps, flocking_kdtree))
    print(f"flocking in numpy, N = {world.n}, radius network rho = {rho} m, euler, best of {rounds} x {steps} steps:")
    print(f"  neighbours only:       sim.neighbors {neighbours_grid * 1e3:7.2f} ms   "
          f"cKDTree.query_pairs {neighbours_tree * 1e3:7.2f} ms   ({neighbours_tree / neighbours_grid:.2f}x)")
    print(f"  whole step (law + sim.step): over sim.neighbors {grid * 1e3:7.2f} ms   "
          f"over cKDTree {tree * 1e3:7.2f} ms   -> {tree / grid:.2f}x faster with sim.neighbors")
    pairs_benchmark(world, probe, steps, rounds)
    return tree / grid


def pairs_benchmark(world, probe, steps, rounds):
    """Each pair once: the law over sim.pairs against the same law over cKDTree.query_pairs."""
    difference = np.max(np.abs(flocking.flocking_over_pairs(probe) - flocking_kdtree_pairs(probe)))
    assert difference < 1e-12, difference
    rho = world.network["rho"]
    search = best_of(rounds, lambda: timed(lambda: probe.pairs(rho), 20))
    search_tree = best_of(rounds, lambda: timed(
        lambda: cKDTree(probe.positions).query_pairs(rho, output_type="ndarray"), 20))
    grid = tree = float("inf")
    for _ in range(rounds):
        grid = min(grid, seconds_per_step(world, steps, flocking.flocking_over_pairs))
        tree = min(tree, seconds_per_step(world, steps, flocking_kdtree_pairs))
    print(f"  each pair once:   sim.pairs {search * 1e3:7.2f} ms   cKDTree.query_pairs {search_tree * 1e3:7.2f} ms   "
          f"({search_tree / search:.2f}x)")
    print(f"  whole step (law over pairs + sim.step): over sim.pairs {grid * 1e3:7.2f} ms   "
          f"over cKDTree {tree * 1e3:7.2f} ms   -> {tree / grid:.2f}x faster with sim.pairs")


def timed(f, repeats):
    start = time.perf_counter()
    for _ in range(repeats):
        f()
    return (time.perf_counter() - start) / repeats


def boundary_benchmark(steps, rounds):
    world = sb.world_from_yaml(f"""name: boundary
seed: 1
time: {{dt: 0.01, duration: {steps * 0.01}}}
physics: euler
robots:
  - {{model: single_integrator, radius: 0.05, count: 100, position: {{lattice: {{min: [0, 0], max: [20, 20]}}}}}}
network: {{type: complete}}
controller: {{type: consensus, gain: 0}}
""")
    zeros = np.zeros((world.n, 2))

    def whole_run(**how):
        sim = sb.Simulation(world)
        start = time.perf_counter()
        sim.run(**how)
        return (time.perf_counter() - start) / (world.steps + 1)

    def python_loop():
        sim = sb.Simulation(world)
        start = time.perf_counter()
        while not sim.done:
            sim.step(zeros)
        return (time.perf_counter() - start) / (world.steps + 1)

    cpp = callback = loop = float("inf")
    for _ in range(rounds):
        cpp = min(cpp, whole_run())
        callback = min(callback, whole_run(controller=lambda sim: zeros))
        loop = min(loop, python_loop())
    print(f"Python boundary, N = {world.n} (euler, collisions checked), best of {rounds} runs of {world.steps} steps:")
    print(f"  sim.run(), the built-in controller, all in C++:        {cpp * 1e6:7.2f} us per step")
    print(f"  sim.run(controller=f), f a no-op Python function:      {callback * 1e6:7.2f} us per step "
          f"(+{(callback - cpp) * 1e6:.2f})")
    print(f"  a Python loop of sim.step(u), u a fixed array:         {loop * 1e6:7.2f} us per step "
          f"(+{(loop - cpp) * 1e6:.2f})")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=30, help="steps per measurement of the flocking benchmark")
    parser.add_argument("--rounds", type=int, default=3, help="measurements; the best is kept")
    args = parser.parse_args()
    flocking_benchmark(args.steps, args.rounds)
    boundary_benchmark(5000, args.rounds)
