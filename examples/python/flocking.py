"""The lab's flocking part written as a student would: R1 alignment, R2 cohesion and R3 separation
over a radius network, the neighbours from swarmbox's grid (sim.neighbors, or sim.pairs: each pair
once) instead of all pairs:
u_i = sum_{j: |p_j - p_i| < rho} alpha (v_j - v_i) + beta (p_j - p_i) + gamma s(p_i - p_j),
s(d) = -grad U_rep(d) = d / |d|^(n+2) for the power repulsion 1/(n |d|^n).

Registered as `student_flocking`: a world says `controller: {type: student_flocking, alpha: 1,
beta: 0.5, gamma: 0.05, n: 2}` over its radius network (examples/python/flocking_radius.yaml).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/flocking.py [WORLD]
"""
import sys
from typing import Any, Dict, Optional, Tuple

import numpy as np
import numpy.typing as npt

import swarmbox as sb

Array = npt.NDArray[np.float64]
Indices = npt.NDArray[np.int64]
Gains = Optional[Dict[str, Any]]  # alpha, beta, gamma, separation: {n}; None: the world's own


def radius(sim: sb.RunView) -> float:
    """rho, the world's radius network's."""
    network = sim.world.network
    assert network is not None, "flocking over neighbours needs the world's radius network"
    return float(network["rho"])


def pair_terms(sim: sb.RunView, i: Indices, j: Indices, c: Gains = None) -> Tuple[Array, Array]:
    """The law's term of each pair (robot i's from j), per coordinate (c: the gains, the world's
    flocking block by default). Written per coordinate: gathering 1-D arrays is numpy's fast path."""
    c = sim.world.controller if c is None else c
    alpha, beta, gamma, n = c["alpha"], c["beta"], c["gamma"], c["separation"]["n"]
    x, y = sim.positions[:, 0], sim.positions[:, 1]
    vx, vy = sim.velocities[:, 0], sim.velocities[:, 1]
    dx, dy = x[j] - x[i], y[j] - y[i]  # p_j - p_i
    tx = alpha * (vx[j] - vx[i]) + beta * dx
    ty = alpha * (vy[j] - vy[i]) + beta * dy
    if gamma != 0:
        r = np.sqrt(dx * dx + dy * dy)
        push = gamma / r ** (n + 2)  # s(p_i - p_j) = (p_i - p_j) / |p_i - p_j|^(n+2)
        tx -= push * dx
        ty -= push * dy
    return tx, ty


def law_over_pairs(sim: sb.RunView, i: Indices, j: Indices, c: Gains = None) -> Array:
    """u from the directed pairs (i hears j), one entry per pair, summed per robot."""
    tx, ty = pair_terms(sim, i, j, c)
    return np.column_stack([np.bincount(i, tx, sim.n), np.bincount(i, ty, sim.n)])


def flocking(sim: sb.RunView, c: Gains = None) -> Array:
    indptr, j = sim.neighbors(radius(sim))
    i = np.repeat(np.arange(sim.n), np.diff(indptr))  # the row of each neighbour pair
    return law_over_pairs(sim, i, j, c)


def law_over_unique_pairs(sim: sb.RunView, i: Indices, j: Indices, c: Gains = None) -> Array:
    """The same law over each pair once (i < j). Every term is antisymmetric — robot j's term from
    i is minus robot i's from j — so it is computed once, added to i and taken from j: half the
    arithmetic of the rows, and no np.repeat."""
    tx, ty = pair_terms(sim, i, j, c)
    return np.column_stack([np.bincount(i, tx, sim.n) - np.bincount(j, tx, sim.n),
                            np.bincount(i, ty, sim.n) - np.bincount(j, ty, sim.n)])


def flocking_over_pairs(sim: sb.RunView, c: Gains = None) -> Array:
    """flocking() over sim.pairs: each pair once, from the grid's own buffers."""
    i, j = sim.pairs(radius(sim))
    return law_over_unique_pairs(sim, i, j, c)


def named_flocking(params: sb.ControllerParams) -> sb.Law:
    """The factory of {type: student_flocking, alpha, beta, gamma, n}: the built-in's defaults."""
    c = {"alpha": params.number("alpha", 1.0), "beta": params.number("beta", 0.0),
         "gamma": params.number("gamma", 0.0), "separation": {"n": params.number("n", 1.0)}}
    return lambda sim: flocking(sim, c)


sb.register_controller("student_flocking", named_flocking, replace=True)


if __name__ == "__main__":
    world = sb.load_world(sys.argv[1] if len(sys.argv) > 1 else "worlds/flocking_radius.yaml")
    summary = sb.Simulation(world).run(controller=flocking, out="renders/python_flocking")
    f = summary["flocking"]
    print("final velocity disagreement:", f["final_velocity_disagreement"], "m/s;",
          summary["collisions"]["count"], "collisions; outputs in renders/python_flocking")
