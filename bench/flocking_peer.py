"""The numpy + scipy peer of swarmbox's flocking: what a careful afternoon's script of the same law
looks like, for bench/bench_vs_numpy.py to run beside `swarmbox run`.

The law is swarmbox's R1 + R2 + R3 over a radius network (a_ij = 1 for ‖p_j − p_i‖ < ρ):

    u_i = Σ_j α (v_j − v_i) + β (p_j − p_i) + γ (p_i − p_j) / ‖p_i − p_j‖ⁿ⁺²

with the power-law separation of exponent n, integrated by explicit Euler as swarmbox's euler
backend does (p += dt·v, then v += dt·u, both from the state at the start of the step).
Neighbours come from scipy.spatial.cKDTree.query_pairs; each pair is evaluated once and its
contribution scattered to both ends with np.bincount.
"""
import numpy as np
from scipy.spatial import cKDTree


def controls(p, v, rho, alpha, beta, gamma, n):
    """u (N × 2) for positions p and velocities v (N × 2 each)."""
    count = len(p)
    pairs = cKDTree(p).query_pairs(rho, output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    d = p[j] - p[i]
    r2 = np.einsum("ij,ij->i", d, d)
    keep = r2 < rho * rho  # query_pairs includes ‖d‖ = ρ; swarmbox's network does not
    i, j, d, r2 = i[keep], j[keep], d[keep], r2[keep]
    # the pair's term on i; j receives its negative (every term is odd in p_j − p_i, v_j − v_i)
    rn2 = r2 * np.sqrt(r2) if n == 1 else r2 ** ((n + 2) / 2)
    f = alpha * (v[j] - v[i]) + beta * d - (gamma / rn2)[:, None] * d
    u = np.empty_like(p)
    for axis in (0, 1):
        u[:, axis] = np.bincount(i, f[:, axis], count) - np.bincount(j, f[:, axis], count)
    return u


def run(p, v, steps, dt, rho, alpha, beta, gamma, n):
    """The state after `steps` Euler steps from (p, v); returns new arrays."""
    p, v = p.copy(), v.copy()
    for _ in range(steps):
        u = controls(p, v, rho, alpha, beta, gamma, n)
        p += dt * v
        v += dt * u
    return p, v
