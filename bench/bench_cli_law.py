"""What a law written in Python costs the swarmbox program (`swarmbox run --plugin laws.py`) beyond
its own numpy work, side by side in one run: N = 100 single integrators turning about their
centroid for 10,000 steps (euler, collisions checked, trajectory thinned), driven by

1. the law u = k J (p - mean(p)) in C++, a plugin (build/libbench_rotation_plugin.so), and
2. the same law in numpy, registered under the same name and loaded with --plugin laws.py;
   minus 3. the numpy law's own work: the same expression on plain numpy arrays, 10,000 times
   (in a tight loop, where its caches stay warm: inside a step they do not);
4. the bare boundary: a Python law that reads sim.positions and returns a ready (N, 2) array,
   against a C++ law that leaves the controls at zero (bench_idle).
All are user laws, so every run does the same around them (no built-in law's analyses).
The program's start-up (the interpreter, numpy's import) is taken out by also running 10 steps;
everything runs on one core, interleaved, best of R rounds each.

    /usr/bin/python3 bench/bench_cli_law.py [--program build/swarmbox] [--rounds R]
"""
import argparse
import os
import pathlib
import subprocess
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
N, STEPS, FEW = 100, 10_000, 10

WORLD = """name: 100 robots turning about their centroid
seed: 7
time: {{dt: 0.01, duration: {duration}}}
physics: euler
robots:
  - {{model: single_integrator, radius: 0, count: {n}, position: {{uniform: {{min: [0, 0], max: [10, 10]}}}}}}
controller: {controller}
"""

LAWS = '''import numpy as np
import swarmbox as sb

def bench_rotation(p):
    k = p.number("gain", 1.0)
    def law(sim):
        d = sim.positions
        d = d - d.mean(axis=0)
        return k * np.column_stack([-d[:, 1], d[:, 0]])
    return law

def bench_idle(p):
    p.number("gain", 1.0)
    zeros = np.zeros((100, 2))
    def law(sim):
        sim.positions
        return zeros
    return law

sb.register_controller("bench_rotation", bench_rotation)
sb.register_controller("bench_idle", bench_idle)
'''


def run_seconds(program, world, plugin, out):
    args = [program, "run", str(world), "--out", str(out), "-q", "--no-plots", "--every", str(STEPS)]
    if plugin:
        args += ["--plugin", str(plugin)]
    start = time.perf_counter()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def law_seconds():
    """The law's own numpy work: the same expression over plain arrays."""
    p = np.random.default_rng(7).uniform(0, 10, (N, 2))
    start = time.perf_counter()
    for _ in range(STEPS):
        d = p - p.mean(axis=0)
        1.0 * np.column_stack([-d[:, 1], d[:, 0]])
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--program", default=str(ROOT / "build" / "swarmbox"))
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        (tmp / "laws.py").write_text(LAWS)
        worlds = {}
        kinds = {"cpp": "bench_rotation", "python": "bench_rotation", "cpp_idle": "bench_idle", "python_idle": "bench_idle"}
        for kind, law in kinds.items():
            controller = "{type: " + law + ", gain: 1}"
            for steps in (STEPS, FEW):
                path = tmp / f"{kind}_{steps}.yaml"
                path.write_text(WORLD.format(duration=steps * 0.01, n=N, controller=controller))
                worlds[kind, steps] = path
        best = {}
        for _ in range(args.rounds):  # interleaved, best of each
            for kind in kinds:
                plugin = (tmp / "laws.py" if kind.startswith("python")
                          else pathlib.Path(args.program).parent / "libbench_rotation_plugin.so")
                for steps in (STEPS, FEW):
                    t = run_seconds(args.program, worlds[kind, steps], plugin, tmp / "out")
                    best[kind, steps] = min(best.get((kind, steps), t), t)
            best["law"] = min(best.get("law", 1e9), law_seconds())
        per_step = {kind: (best[kind, STEPS] - best[kind, FEW]) / (STEPS - FEW) * 1e6 for kind in kinds}
        law = best["law"] / STEPS * 1e6
        start_up = best["python", FEW] - best["cpp", FEW]
        print(f"N = {N}, {STEPS} steps, best of {args.rounds} (program: {args.program})")
        print(f"  the law in C++ (a plugin):   {per_step['cpp']:7.2f} µs per step")
        print(f"  Python law via --plugin:     {per_step['python']:7.2f} µs per step")
        print(f"  the law's own numpy work:    {law:7.2f} µs per step")
        print(f"  beyond the law's numpy:      {per_step['python'] - per_step['cpp'] - law:7.2f} µs per step")
        print(f"  the bare boundary:           {per_step['python_idle'] - per_step['cpp_idle']:7.2f} µs per step "
              f"({per_step['python_idle']:.2f} against {per_step['cpp_idle']:.2f})")
        print(f"  start-up (interpreter, numpy): {start_up * 1e3:.0f} ms once")


if __name__ == "__main__":
    os.environ.setdefault("SWARMBOX_THREADS", "1")
    # one core for every measurement: this VM's two cores run at different speeds, and the
    # overhead is a difference of three timings
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    main()
