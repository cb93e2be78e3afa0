"""The lab's consensus part written as a student would, in both forms:
sum form u_i = k sum_j a_ij (p_j - p_i), and Laplacian form U = -k L P with L = D - A.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/consensus.py [WORLD]
"""
import sys

import numpy as np

import swarmbox as sb


def sum_form(sim):
    """u_i = k sum_j a_ij (p_j - p_i), robot by robot."""
    k = sim.world.controller["gain"]
    A = sim.world.adjacency()
    p = sim.positions
    u = np.zeros_like(p)
    for i in range(sim.n):
        u[i] = A[i] @ (p - p[i])  # sum over j of a_ij (p_j - p_i)
    return k * u


def laplacian_form(sim):
    """U = -k L P, L = D - A."""
    k = sim.world.controller["gain"]
    A = sim.world.adjacency()
    L = np.diag(A.sum(axis=1)) - A
    return -k * (L @ sim.positions)


if __name__ == "__main__":
    world = sb.load_world(sys.argv[1] if len(sys.argv) > 1 else "worlds/consensus_graph_path.yaml")
    for law in (sum_form, laplacian_form):
        summary = sb.Simulation(world).run(controller=law)
        c = summary["consensus"]
        print(f"{law.__name__}: meets at {c['measured']['final_centroid']} "
              f"(predicted {c['predicted']['points']}), rate {c['measured']['rate']:.5g}/s "
              f"(predicted {c['predicted']['rate_discrete']:.5g}/s)")
