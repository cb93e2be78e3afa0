"""Barrier-filtered steps per second beside the same world unfiltered, at N = 10 … 10,000
single integrators on a lattice in an arena, each driven by go_to_goal to the mirrored point
(every robot crosses the crowd): python3 bench/barrier_steps.py [--steps K]. Figures in BENCHMARKS.md."""
import argparse
import math
import time

import swarmbox as sb


def world(n, barrier):
    side = math.sqrt(n) * 0.2  # 0.2 m spacing: every robot has neighbours within the cutoff
    yaml = f"""
time: {{dt: 0.033, duration: 1000}}
physics: euler
arena: {{x: [{-side - 1}, {side + 1}], y: [{-side - 1}, {side + 1}]}}
robots:
  - model: single_integrator
    radius: 0.02
    count: {n}
    position: {{lattice: {{min: [{-side / 2}, {-side / 2}], max: [{side / 2}, {side / 2}], jitter: 0.5}}}}
controller: {{type: go_to_goal, goal: [0, 0], speed_limit: 0.2}}
"""
    if barrier:
        yaml += "safety: {barrier: {gain: 100, safety_radius: 0.1, magnitude_limit: 0.2, boundary: true}}\n"
    return sb.world_from_yaml(yaml)


def steps_per_second(n, barrier, steps):
    sim = sb.Simulation(world(n, barrier))
    sim.step()  # warm
    start = time.perf_counter()
    for _ in range(steps):
        sim.step()
    return steps / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=200)
    args = parser.parse_args()
    print("robots  unfiltered [steps/s]  barrier [steps/s]  ratio")
    for n in (10, 100, 1000, 10000):
        steps = max(20, args.steps * 100 // max(n, 100))
        bare = steps_per_second(n, False, steps)
        filtered = steps_per_second(n, True, steps)
        print(f"{n:6d}  {bare:20.0f}  {filtered:17.0f}  {bare / filtered:5.2f}")


if __name__ == "__main__":
    main()
