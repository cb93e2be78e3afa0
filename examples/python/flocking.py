"""The lab's flocking part written as a student would: R1 alignment, R2 cohesion and R3 separation
over a radius network, the neighbours from swarmbox's grid (sim.neighbors) instead of all pairs:
u_i = sum_{j: |p_j - p_i| < rho} alpha (v_j - v_i) + beta (p_j - p_i) + gamma s(p_i - p_j),
s(d) = -grad U_rep(d) = d / |d|^(n+2) for the power repulsion 1/(n |d|^n).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/flocking.py [WORLD]
"""
import sys

import numpy as np

import swarmbox as sb


def flocking(sim):
    c = sim.world.controller
    alpha, beta, gamma, n = c["alpha"], c["beta"], c["gamma"], c["separation"]["n"]
    indptr, j = sim.neighbors(sim.world.network["rho"])
    i = np.repeat(np.arange(sim.n), np.diff(indptr))  # the row of each neighbour pair
    p, v = sim.positions, sim.velocities
    dp = p[j] - p[i]
    terms = alpha * (v[j] - v[i]) + beta * dp
    if gamma != 0:
        d = -dp  # p_i - p_j
        terms += gamma * d / (np.linalg.norm(d, axis=1) ** (n + 2))[:, None]
    return np.column_stack([np.bincount(i, terms[:, 0], sim.n), np.bincount(i, terms[:, 1], sim.n)])


if __name__ == "__main__":
    world = sb.load_world(sys.argv[1] if len(sys.argv) > 1 else "worlds/flocking_radius.yaml")
    summary = sb.Simulation(world).run(controller=flocking, out="renders/python_flocking")
    f = summary["flocking"]
    print("final velocity disagreement:", f["final_velocity_disagreement"], "m/s;",
          summary["collisions"]["count"], "collisions; outputs in renders/python_flocking")
