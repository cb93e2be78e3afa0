"""The lab's navigation part written as a student would: u = -grad U for a single integrator, and
the proportional speed/heading tracker for the unicycle, driving swarmbox's Simulation.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/potential_field.py [WORLD]

Registered as `student_potential_field`: {type: student_potential_field, goal: [x, y], alpha, beta,
n, k1, k2, vmax} (examples/python/unicycle_point_obstacle.yaml).

U = alpha/2 |p - g|^2 + sum over obstacles of beta / (n |d|^n), with d = (p - c)(1 - R/|p - c|)
the vector from the obstacle's perimeter (d = p - c for a point obstacle).
"""
import sys
from typing import Any, Callable, Dict, Optional

import numpy as np
import numpy.typing as npt

import swarmbox as sb

Array = npt.NDArray[np.float64]
Gains = Optional[Dict[str, Any]]  # goal, alpha, beta, repulsive: {n}, k1, k2, vmax; None: the world's own


def gradient(sim: sb.RunView, p: Array, c: Gains = None) -> Array:
    """grad U at the robots' positions p, (N, 2) (c: the gains, the world's block by default)."""
    c = sim.world.controller if c is None else c
    g: Array = c["alpha"] * (p - np.asarray(c["goal"]))
    if c["beta"] == 0:
        return g
    n = c["repulsive"]["n"]
    for obstacle in sim.world.obstacles:
        r = p - np.asarray(obstacle["center"])
        d = r if obstacle["radius"] == 0 else (1 - obstacle["radius"] / np.linalg.norm(r, axis=1))[:, None] * r
        # grad of beta / (n |d|^n) = -beta d / |d|^(n+2)
        g = g - c["beta"] * d / np.linalg.norm(d, axis=1)[:, None] ** (n + 2)
    return g


def reference_velocity(sim: sb.RunView, c: Gains = None) -> Array:
    """-grad U, saturated at vmax."""
    c = sim.world.controller if c is None else c
    u = -gradient(sim, sim.positions, c)
    vmax = c["vmax"]
    if vmax is not None:
        speed = np.linalg.norm(u, axis=1)
        u = np.where((speed > vmax)[:, None], u * (vmax / np.maximum(speed, 1e-300))[:, None], u)
    return u


def single_integrator(sim: sb.RunView, c: Gains = None) -> Array:
    """u = -grad U."""
    return reference_velocity(sim, c)


def unicycle(sim: sb.RunView, c: Gains = None) -> Array:
    """u1 = -k1 (v - v_ref), u2 = -k2 atan(tan((theta - theta_ref) / 2))."""
    c = sim.world.controller if c is None else c
    ref = reference_velocity(sim, c)
    v_ref = np.linalg.norm(ref, axis=1)
    theta_ref = np.arctan2(ref[:, 1], ref[:, 0])
    u1 = -c["k1"] * (sim.speeds - v_ref)
    u2 = -c["k2"] * np.arctan(np.tan((sim.headings - theta_ref) / 2))
    return np.column_stack([u1, u2])


def law_for(world: sb.World) -> Callable[..., Array]:  # f(sim, c=None)
    return unicycle if world.models[0] == "unicycle" else single_integrator


def named_potential_field(params: sb.ControllerParams) -> sb.Law:
    """The factory of {type: student_potential_field, goal, alpha, beta, n, k1, k2, vmax}: the
    built-in's defaults, the law chosen by the robots' model at the first step."""
    c = {"goal": params.point("goal"), "alpha": params.number("alpha", 1.0), "beta": params.number("beta", 1.0),
         "repulsive": {"n": params.number("n", 1.0)}, "k1": params.number("k1", 1.0),
         "k2": params.number("k2", 10.0), "vmax": params.number("vmax") if params.has("vmax") else None}
    return lambda sim: law_for(sim.world)(sim, c)


sb.register_controller("student_potential_field", named_potential_field, replace=True)


if __name__ == "__main__":
    world = sb.load_world(sys.argv[1] if len(sys.argv) > 1 else "worlds/unicycle_point_obstacle.yaml")
    summary = sb.Simulation(world).run(controller=law_for(world), out="renders/python_potential_field")
    print("final distance to the goal:", summary["goal"]["final_distance"], "m;",
          summary["collisions"]["count"], "collisions; outputs in renders/python_potential_field")
