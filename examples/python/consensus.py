"""The lab's consensus part written as a student would, in both forms:
sum form u_i = k sum_j a_ij (p_j - p_i), and Laplacian form U = -k L P with L = D - A.
Both are registered by name, so a world can say `controller: {type: laplacian_consensus, gain: 1}`
(examples/python/consensus_path.yaml).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/consensus.py [WORLD]
"""
import functools
import sys
from typing import Callable, Optional

import numpy as np
import numpy.typing as npt

import swarmbox as sb


def sum_form(sim: sb.RunView, k: Optional[float] = None) -> npt.NDArray[np.float64]:
    """u_i = k sum_j a_ij (p_j - p_i), robot by robot (k: the world's consensus gain by default)."""
    k = sim.world.controller["gain"] if k is None else k
    A = sim.world.adjacency()
    assert A is not None, "consensus needs the world's network"
    p = sim.positions
    u = np.zeros_like(p)
    for i in range(sim.n):
        u[i] = A[i] @ (p - p[i])  # sum over j of a_ij (p_j - p_i)
    return k * u


def laplacian_form(sim: sb.RunView, k: Optional[float] = None) -> npt.NDArray[np.float64]:
    """U = -k L P, L = D - A."""
    k = sim.world.controller["gain"] if k is None else k
    A = sim.world.adjacency()
    assert A is not None, "consensus needs the world's network"
    L = np.diag(A.sum(axis=1)) - A
    return -k * (L @ sim.positions)


def named(form: Callable[..., npt.NDArray[np.float64]]) -> sb.ControllerFactory:
    """The factory a world's block {type: NAME, gain: k} calls: the law with its gain."""
    return lambda params: functools.partial(form, k=params.number("gain", 1.0))


sb.register_controller("sum_consensus", named(sum_form), replace=True)
sb.register_controller("laplacian_consensus", named(laplacian_form), replace=True)


if __name__ == "__main__":
    world = sb.load_world(sys.argv[1] if len(sys.argv) > 1 else "worlds/consensus_graph_path.yaml")
    for law in (sum_form, laplacian_form):
        summary = sb.Simulation(world).run(controller=law)
        c = summary["consensus"]
        print(f"{law.__name__}: meets at {c['measured']['final_centroid']} "
              f"(predicted {c['predicted']['points']}), rate {c['measured']['rate']:.5g}/s "
              f"(predicted {c['predicted']['rate_discrete']:.5g}/s)")
