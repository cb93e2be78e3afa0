"""swarmbox against its numpy peer (bench/flocking_peer.py), side by side in one run, on the starts
users write: N robots uniform at random in an L × L box at 1 robot per m² (overlaps and all).

For each N, `swarmbox run` (euler, --no-plots) runs the world twice, for S steps and for 1 step;
the difference is the stepping cost with the start-up (loading, generating, writing) subtracted.
The peer starts from swarmbox's step 0 as read back from trajectory.csv, steps S times in-process,
and its final state is compared with swarmbox's last step (to 1e-9, relative above 1 m or 1 m/s).

    /usr/bin/python3 bench/bench_vs_numpy.py [--swarmbox build/swarmbox] [--sizes 1000,10000,100000]
"""
import argparse
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import flocking_peer  # noqa: E402

LAW = {"alpha": 0.5, "beta": 0.05, "gamma": 0.1, "n": 1, "rho": 1.7}
DT = 0.01


def world_yaml(n, steps, seed):
    side = np.sqrt(n)  # 1 robot per m²
    return f"""name: uniform flock, N = {n}
seed: {seed}
physics: euler
time: {{dt: {DT}, duration: {steps * DT}}}
robots:
  - model: double_integrator
    radius: 0.1
    count: {n}
    position: {{uniform: {{min: [0, 0], max: [{side}, {side}]}}}}
    velocity: {{normal: {{mean: [1, 0.3], std: 0.5}}}}
network: {{type: radius, rho: {LAW['rho']}}}
controller: {{type: flocking, alpha: {LAW['alpha']}, beta: {LAW['beta']}, gamma: {LAW['gamma']},
             separation: {{kind: power, n: {LAW['n']}}}}}
"""


def swarmbox_run(binary, folder, n, steps, seed):
    """Wall seconds of one whole `swarmbox run`, and its output folder."""
    world = folder / f"n{n}_s{steps}.yaml"
    world.write_text(world_yaml(n, steps, seed))
    out = folder / f"out_n{n}_s{steps}"
    start = time.perf_counter()
    subprocess.run([binary, "run", str(world), "--out", str(out), "-q", "--no-plots", "--every", str(steps)],
                   check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start, out


def read_steps(csv):
    """{step: (p, v)} from a trajectory.csv holding whole steps, robots in id order."""
    table = np.loadtxt(csv, delimiter=",", skiprows=1)
    states = {}
    for step in np.unique(table[:, 0]).astype(int):
        rows = table[table[:, 0] == step]
        rows = rows[np.argsort(rows[:, 2])]
        states[step] = (rows[:, 3:5].copy(), rows[:, 7:9].copy())
    return states


def worst_difference(a, b):
    return float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b))))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--swarmbox", default=str(pathlib.Path(__file__).resolve().parents[1] / "build" / "swarmbox"))
    parser.add_argument("--sizes", default="1000,10000,100000")
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--rounds", type=int, default=3, help="best of this many timings of each")
    args = parser.parse_args()
    print(f"{'N':>8} {'steps':>6} {'swarmbox ms/step':>17} {'numpy ms/step':>14} {'ratio':>6} {'max diff':>9}")
    with tempfile.TemporaryDirectory() as scratch:
        folder = pathlib.Path(scratch)
        for n in (int(s) for s in args.sizes.split(",")):
            steps = max(20, min(2000, 4_000_000 // n))
            full = min(swarmbox_run(args.swarmbox, folder, n, steps, args.seed)[0] for _ in range(args.rounds))
            start_up = min(swarmbox_run(args.swarmbox, folder, n, 1, args.seed)[0] for _ in range(args.rounds))
            ours = (full - start_up) / (steps - 1)
            states = read_steps(folder / f"out_n{n}_s{steps}" / "trajectory.csv")
            p0, v0 = states[0]
            law = {k: LAW[k] for k in ("rho", "alpha", "beta", "gamma", "n")}
            peer, result = float("inf"), None
            for _ in range(args.rounds):
                start = time.perf_counter()
                result = flocking_peer.run(p0, v0, steps, DT, **law)
                peer = min(peer, (time.perf_counter() - start) / steps)
            p1, v1 = states[steps]
            diff = max(worst_difference(result[0], p1), worst_difference(result[1], v1))
            print(f"{n:>8} {steps:>6} {ours * 1e3:>17.3f} {peer * 1e3:>14.3f} {peer / ours:>6.2f} {diff:>9.1e}",
                  flush=True)
            if diff > 1e-9:
                sys.exit(f"the peer and swarmbox disagree at N = {n}: {diff:.3g}")


if __name__ == "__main__":
    main()
