"""What a law written in Python costs the swarmbox program (`swarmbox run --plugin laws.py`) beyond
its own numpy work, side by side in one run: N = 100 single integrators, all-to-all consensus for
10,000 steps (euler, collisions checked, trajectory thinned), driven by

1. the built-in consensus law (C++), and
2. the same law in numpy, registered by name and loaded with --plugin, u = k N (mean(p) - p);

minus 3. that law's own work: the same function called on plain numpy arrays, 10,000 times.
The program's start-up (the interpreter, numpy's import) is taken out by also running 10 steps.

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

WORLD = """name: consensus of 100, all to all
seed: 7
time: {{dt: 0.01, duration: {duration}}}
physics: euler
robots:
  - {{model: single_integrator, radius: 0, count: {n}, position: {{uniform: {{min: [0, 0], max: [10, 10]}}}}}}
network: {{type: complete}}
controller: {controller}
"""

LAWS = '''import numpy as np
import swarmbox as sb

def bench_consensus(p):
    k = p.number("gain", 1.0)
    return lambda sim: k * sim.n * (sim.positions.mean(axis=0) - sim.positions)

sb.register_controller("bench_consensus", bench_consensus)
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
        1.0 * N * (p.mean(axis=0) - p)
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
        for kind, controller in (("cpp", "{type: consensus, gain: 1}"), ("python", "{type: bench_consensus, gain: 1}")):
            for steps in (STEPS, FEW):
                path = tmp / f"{kind}_{steps}.yaml"
                path.write_text(WORLD.format(duration=steps * 0.01, n=N, controller=controller))
                worlds[kind, steps] = path
        best = {}
        for _ in range(args.rounds):  # interleaved, best of each
            for kind in ("cpp", "python"):
                plugin = tmp / "laws.py" if kind == "python" else None
                for steps in (STEPS, FEW):
                    t = run_seconds(args.program, worlds[kind, steps], plugin, tmp / "out")
                    best[kind, steps] = min(best.get((kind, steps), t), t)
            best["law"] = min(best.get("law", 1e9), law_seconds())
        per_step = {kind: (best[kind, STEPS] - best[kind, FEW]) / (STEPS - FEW) * 1e6 for kind in ("cpp", "python")}
        law = best["law"] / STEPS * 1e6
        start_up = best["python", FEW] - best["cpp", FEW]
        print(f"N = {N}, {STEPS} steps, best of {args.rounds} (program: {args.program})")
        print(f"  built-in law (C++):          {per_step['cpp']:7.2f} µs per step")
        print(f"  Python law via --plugin:     {per_step['python']:7.2f} µs per step")
        print(f"  the law's own numpy work:    {law:7.2f} µs per step")
        print(f"  overhead beyond the law:     {per_step['python'] - per_step['cpp'] - law:7.2f} µs per step")
        print(f"  start-up (interpreter, numpy): {start_up * 1e3:.0f} ms once")


if __name__ == "__main__":
    os.environ.setdefault("SWARMBOX_THREADS", "1")
    main()
