"""The Robotarium-class worlds against an independent reference of their equations, written here
in numpy with cvxopt's QP solver (nothing of swarmbox's C++): the go_to_goal laws, the
single-integrator ↔ unicycle map, the decentralized barrier certificate with the arena's boundary
and the speed octagon, the GRITSbot's wheel clipping and the Euler step. Positions must agree to
1e-6 m at every step."""
import math
import pathlib

import numpy as np
import pytest

import swarmbox as sb

cvxopt = pytest.importorskip("cvxopt")
cvxopt.solvers.options.update(show_progress=False, abstol=1e-11, reltol=1e-11, feastol=1e-11, refinement=2)

WORLDS = pathlib.Path(__file__).resolve().parents[2] / "worlds" / "robotarium"


def polish(x, target, a, b):
    """cvxopt's interior point stops within its tolerance of the optimum; the optimum itself is the
    target's projection onto the constraints active there (one line, or the vertex of two): solved
    exactly, kept when feasible, so that 2,000 steps of a chaotic swarm do not add up its error."""
    scale = 1e-7 * np.maximum(1.0, np.abs(b))
    active = np.flatnonzero(b - a @ x < scale)
    if len(active) == 0:
        exact = target
    elif len(active) == 1:
        k = active[0]
        exact = target - (a[k] @ target - b[k]) / (a[k] @ a[k]) * a[k]
    else:
        exact = np.linalg.lstsq(a[active], b[active], rcond=None)[0]
    return exact if np.all(a @ exact <= b + 1e-9 * np.maximum(1.0, np.abs(b))) else x


def barrier(q, u_hat, offsets, gain, radius, limit, arena):
    """Each robot's own QP: min ‖u − û‖² s.t. −2 (q_i − q_j)ᵀ u ≤ γ/2 h³ (h = ‖q_i − q_j‖² − (r + l_i + l_j)²),
    the boundary u_y ≤ 0.4 γ (y_max − r/2 − l_i − y)³ and so on, and a_mᵀ u ≤ s cos(π/8)."""
    n = len(q)
    out = np.empty_like(u_hat)
    for i in range(n):
        rows, bounds = [], []
        for m in range(8):
            a = m * math.pi / 4
            rows.append([math.cos(a), math.sin(a)])
            bounds.append(limit * math.cos(math.pi / 8))
        keep = radius / 2 + offsets[i]
        (x0, x1), (y0, y1) = arena
        x, y = q[i]
        for a, b in (([0, 1], (y1 - keep - y) ** 3), ([0, -1], (y - y0 - keep) ** 3),
                     ([1, 0], (x1 - keep - x) ** 3), ([-1, 0], (x - x0 - keep) ** 3)):
            rows.append(a)
            bounds.append(0.4 * gain * b)
        for j in range(n):
            if j == i:
                continue
            e = q[i] - q[j]
            h = e @ e - (radius + offsets[i] + offsets[j]) ** 2
            rows.append(list(-2 * e))
            bounds.append(gain / 2 * h ** 3)
        # a bound beyond |a|·s cannot bind inside the speed octagon (|u| ≤ s): leaving it out keeps
        # cvxopt well scaled (γ h³ reaches 10⁵ across the arena) and changes no optimum
        keep = [k for k in range(len(rows)) if k < 8 or bounds[k] <= np.linalg.norm(rows[k]) * limit * 1.01]
        rows = [rows[k] for k in keep]
        bounds = [bounds[k] for k in keep]
        sol = cvxopt.solvers.qp(cvxopt.matrix(2 * np.eye(2)), cvxopt.matrix(-2 * u_hat[i]),
                                cvxopt.matrix(np.array(rows, dtype=float)), cvxopt.matrix(np.array(bounds, dtype=float)))
        assert sol["status"] == "optimal", sol["status"]
        out[i] = polish(np.array(sol["x"]).ravel(), u_hat[i], np.array(rows, dtype=float), np.array(bounds))
    return out


def go_to_goal(points, goals, gain, limit):
    u = gain * (goals - points)
    norms = np.linalg.norm(u, axis=1)
    over = norms > limit
    u[over] *= (limit / norms[over])[:, None]
    return u


def circle(n, radius, phase):
    a = phase + 2 * math.pi * np.arange(n) / n
    return np.stack([radius * np.cos(a), radius * np.sin(a)], axis=1)


def run_swarmbox(world):
    sim = sb.Simulation(world)
    positions = [sim.positions.copy()]
    while not sim.done:
        sim.step()
        positions.append(sim.positions.copy())
    return np.array(positions[:-1]), sim


def test_si_barriers_agrees_with_the_reference():
    world = sb.load_world(str(WORLDS / "si_barriers.yaml"))
    ours, _ = run_swarmbox(world)
    n, dt = 8, 0.033
    p = circle(n, 0.8, 0.1)
    goals = circle(n, 0.8, 0.1 + math.pi)
    worst = 0.0
    for k in range(len(ours)):
        worst = max(worst, np.abs(ours[k] - p).max())
        u = barrier(p, go_to_goal(p, goals, 1.0, 0.15), np.zeros(n), 100, 0.17, 0.2, ((-1.6, 1.6), (-1.0, 1.0)))
        p = p + dt * u
    assert worst < 1e-6, worst


def test_uni_barriers_on_gritsbots_agrees_with_the_reference():
    world = sb.load_world(str(WORLDS / "uni_barriers.yaml"))
    ours, sim = run_swarmbox(world)
    n, dt, l = 8, 0.033, 0.03
    r_wheel, base, max_wheel = 0.016, 0.11, 0.2 / 0.016  # Robotarium's GRITSbot
    p = circle(n, 0.8, 0.0)
    theta = np.array([0.3, 1.2, 2.0, 2.9, 3.5, 4.4, 5.2, 6.0])
    goals = circle(n, 0.8, math.pi)
    worst = 0.0
    for k in range(len(ours)):
        worst = max(worst, np.abs(ours[k] - p).max())
        c, s = np.cos(theta), np.sin(theta)
        q = p + l * np.stack([c, s], axis=1)
        dxi = barrier(q, go_to_goal(q, goals, 1.0, 0.15), np.full(n, l), 150, 0.12, 0.2, ((-1.6, 1.6), (-1.0, 1.0)))
        v = c * dxi[:, 0] + s * dxi[:, 1]
        w = (-s * dxi[:, 0] + c * dxi[:, 1]) / l
        # Robotarium's _threshold: each wheel clipped on its own
        left = np.clip((2 * v - base * w) / (2 * r_wheel), -max_wheel, max_wheel)
        right = np.clip((2 * v + base * w) / (2 * r_wheel), -max_wheel, max_wheel)
        v, w = r_wheel * (left + right) / 2, r_wheel * (right - left) / base
        p = p + dt * np.stack([v * c, v * s], axis=1)
        theta = np.arctan2(np.sin(theta + dt * w), np.cos(theta + dt * w))
    assert worst < 1e-6, worst
    safety = sim.summary()["safety"]
    assert safety["steps_changed"] > 0 and safety["infeasible"] == 0


GRITSBOT = dict(r=0.016, base=0.11, max_wheel=0.2 / 0.016)  # Robotarium's robotarium_abc.py
ARENA = ((-1.6, 1.6), (-1.0, 1.0))


def wrap(a):
    return np.arctan2(np.sin(a), np.cos(a))


def gritsbot_step(p, theta, v, w, dt):
    """Robotarium's _threshold (each wheel clipped) and its Euler step."""
    g = GRITSBOT
    left = np.clip((2 * v - g["base"] * w) / (2 * g["r"]), -g["max_wheel"], g["max_wheel"])
    right = np.clip((2 * v + g["base"] * w) / (2 * g["r"]), -g["max_wheel"], g["max_wheel"])
    v, w = g["r"] * (left + right) / 2, g["r"] * (right - left) / g["base"]
    p = p + dt * np.stack([v * np.cos(theta), v * np.sin(theta)], axis=1)
    return p, wrap(theta + dt * w)


def unicycle_barrier(p, theta, v, w, l, gain, radius, limit):
    """The barrier on the points l ahead of the axles: (v, ω) → q̇, filtered, and back."""
    c, s = np.cos(theta), np.sin(theta)
    q = p + l * np.stack([c, s], axis=1)
    dxi = np.stack([v * c - l * w * s, v * s + l * w * c], axis=1)
    dxi = barrier(q, dxi, np.full(len(p), l), gain, radius, limit, ARENA)
    return c * dxi[:, 0] + s * dxi[:, 1], (-s * dxi[:, 0] + c * dxi[:, 1]) / l


def clf_pose(p, theta, goals, goal_headings, wheel_limit):
    """Robotarium's create_pose_controller_clf (γ = 1, k = 2.7, h = 1), scaled to the wheel limit."""
    v, w = np.zeros(len(p)), np.zeros(len(p))
    g = GRITSBOT
    for i in range(len(p)):
        th = goal_headings[i]
        d = goals[i] - p[i]
        err = np.array([math.cos(-th) * d[0] - math.sin(-th) * d[1], math.sin(-th) * d[0] + math.cos(-th) * d[1]])
        e = np.linalg.norm(err)
        vartheta = math.atan2(err[1], err[0])
        alpha = wrap(vartheta - (theta[i] - th))
        sinc = 1.0 if abs(alpha) < 1e-6 else math.sin(alpha) / alpha
        v[i] = e * math.cos(alpha)
        w[i] = 2.7 * alpha + math.cos(alpha) * sinc * (alpha + vartheta)
        wheels = np.array([(2 * v[i] - g["base"] * w[i]) / (2 * g["r"]), (2 * v[i] + g["base"] * w[i]) / (2 * g["r"])])
        fastest = np.abs(wheels).max()
        if fastest > wheel_limit:
            v[i] *= wheel_limit / fastest
            w[i] *= wheel_limit / fastest
    return v, w


class HybridPose:
    """Robotarium's create_pose_controller_hybrid with its defaults, approach flags kept."""

    def __init__(self, n):
        self.approaching = np.ones(n, dtype=bool)

    def __call__(self, p, theta, goals, goal_headings):
        v, w = np.zeros(len(p)), np.zeros(len(p))
        for i in range(len(p)):
            vec = goals[i] - p[i]
            dist = np.linalg.norm(vec)
            herr = wrap(goal_headings[i] - theta[i])
            if self.approaching[i] and dist > 0.03 - 0.01:
                if dist > 0.15:
                    vec = 0.15 * vec / dist
                along = math.cos(theta[i]) * vec[0] + math.sin(theta[i]) * vec[1]
                across = -math.sin(theta[i]) * vec[0] + math.cos(theta[i]) * vec[1]
                v[i] = 0.8 * along
                w[i] = math.pi * math.atan2(across, along) / (math.pi / 2)
            elif abs(herr) > 0.05:
                self.approaching[i] = dist > 0.03
                w[i] = 2 * herr
        return v, w


@pytest.mark.parametrize("law", ["clf", "hybrid"])
def test_go_to_pose_agrees_with_the_reference(law):
    world = sb.load_world(str(WORLDS / f"go_to_pose_{law}.yaml"))
    ours, sim = run_swarmbox(world)
    dt = 0.033
    p = np.array([[-1.2, -0.6], [-0.6, 0.6], [0.0, -0.5], [0.7, 0.5], [1.2, -0.3]])
    theta = np.array([0.0, -1.5, 2.0, math.pi, 1.0])
    goals = np.array([[1.0, 0.5], [0.5, -0.6], [-0.8, 0.4], [-1.2, -0.5], [0.2, 0.7]])
    goal_headings = np.array([0.0, math.pi / 2, math.pi, -math.pi / 2, 0.5])
    hybrid = HybridPose(len(p))
    worst = 0.0
    for k in range(len(ours)):
        worst = max(worst, np.abs(ours[k] - p).max())
        v, w = clf_pose(p, theta, goals, goal_headings, 10.0) if law == "clf" else hybrid(p, theta, goals, goal_headings)
        v, w = unicycle_barrier(p, theta, v, w, 0.03, 150, 0.12, 0.2)
        p, theta = gritsbot_step(p, theta, v, w, dt)
    assert worst < 1e-6, worst
    arrival = sim.summary()["arrival"]
    assert arrival["reached"] == 5, arrival


def si_to_uni_projection(theta, dxi, l):
    c, s = np.cos(theta), np.sin(theta)
    return c * dxi[:, 0] + s * dxi[:, 1], (-s * dxi[:, 0] + c * dxi[:, 1]) / l


def test_consensus_on_gritsbots_agrees_with_the_reference():
    world = sb.load_world(str(WORLDS / "consensus.yaml"))
    ours, _ = run_swarmbox(world)
    n, dt, l = 12, 0.033, 0.05
    p = circle(n, 0.8, 0.2)
    theta = np.array([0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, -2.5, -2.0, -1.5, -1.0, -0.5])
    worst = 0.0
    for k in range(len(ours)):
        worst = max(worst, np.abs(ours[k] - p).max())
        q = p + l * np.stack([np.cos(theta), np.sin(theta)], axis=1)
        # Robotarium's cycleGL: each robot hears the one before and the one after
        dxi = (np.roll(q, 1, axis=0) - q) + (np.roll(q, -1, axis=0) - q)
        v, w = si_to_uni_projection(theta, dxi, l)
        p, theta = gritsbot_step(p, theta, v, w, dt)
    assert worst < 1e-6, worst


def go_to_point_start():
    """The go_to_point worlds' starts (positions, headings) and goals."""
    return (np.array([[-1.2, 0.6], [-0.5, -0.5], [0.1, 0.6], [0.6, -0.6], [1.2, 0.4], [1.1, -0.3]]),
            np.array([0.3, -2.0, 1.2, 3.0, -0.7, 2.2]),
            np.array([[0.9, -0.5], [1.0, 0.5], [-0.6, -0.6], [-1.1, 0.4], [-0.2, -0.1], [0.3, 0.1]]))


def test_go_to_point_uni_agrees_with_the_reference():
    world = sb.load_world(str(WORLDS / "go_to_point_uni.yaml"))
    ours, _ = run_swarmbox(world)
    dt, l = 0.033, 0.03
    p, theta, goals = go_to_point_start()
    worst = 0.0
    for k in range(len(ours)):
        worst = max(worst, np.abs(ours[k] - p).max())
        q = p + l * np.stack([np.cos(theta), np.sin(theta)], axis=1)
        dxi = barrier(q, go_to_goal(q, goals, 0.8, 0.15), np.full(len(p), l), 150, 0.12, 0.2, ARENA)
        v, w = si_to_uni_projection(theta, dxi, l)
        p, theta = gritsbot_step(p, theta, v, w, dt)
    assert worst < 1e-6, worst


def heading_map(theta, dxi, gain, limit):
    """create_si_to_uni_dynamics: v = k (cos θ, sin θ)·u, ω = ω_max atan2(across, along)/(π/2)."""
    c, s = np.cos(theta), np.sin(theta)
    along, across = c * dxi[:, 0] + s * dxi[:, 1], -s * dxi[:, 0] + c * dxi[:, 1]
    return gain * along, limit * np.arctan2(across, along) / (math.pi / 2)


def test_go_to_point_si_agrees_with_the_reference():
    world = sb.load_world(str(WORLDS / "go_to_point_si.yaml"))
    ours, sim = run_swarmbox(world)
    dt = 0.033
    p, theta, goals = go_to_point_start()
    worst = 0.0
    for k in range(len(ours)):
        worst = max(worst, np.abs(ours[k] - p).max())
        dxi = barrier(p, go_to_goal(p, goals, 0.8, 0.15), np.zeros(len(p)), 100, 0.15, 0.2, ARENA)
        v, w = heading_map(theta, dxi, 1.0, math.pi)
        p, theta = gritsbot_step(p, theta, v, w, dt)
    assert worst < 1e-6, worst
    assert sim.summary()["safety"]["steps_changed"] > 0


def test_leader_follower_agrees_with_the_reference():
    world = sb.load_world(str(WORLDS / "leader_follower.yaml"))
    ours, _ = run_swarmbox(world)
    dt = 0.033
    p = np.array([[0.0, 0.0], [0.35, 0.3], [0.4, -0.3], [-0.3, 0.35]])
    theta = np.array([0.0, 1.0, -2.0, 2.5])
    waypoints = np.array([[-1, 0.8], [-1, -0.8], [1, -0.8], [1, 0.8]])
    hears = {1: [0, 2, 3], 2: [1, 3], 3: [1, 2]}  # Robotarium's L: followers complete, follower 1 hears the leader
    state = 0
    worst = 0.0
    for k in range(len(ours)):
        worst = max(worst, np.abs(ours[k] - p).max())
        dxi = np.zeros((4, 2))
        for i, neighbours in hears.items():
            for j in neighbours:
                e = p[j] - p[i]
                dxi[i] += 10 * (e @ e - 0.2 ** 2) * e
        norms = np.linalg.norm(dxi, axis=1)
        over = norms > 0.15
        over[0] = False
        dxi[over] *= (0.15 / norms[over])[:, None]
        dxi[0] = go_to_goal(p[:1], waypoints[state][None, :], 0.8, 0.1)[0]
        if np.linalg.norm(p[0] - waypoints[state]) < 0.05:
            state = (state + 1) % 4
        v, w = heading_map(theta, dxi, 0.8, math.pi)
        v, w = unicycle_barrier(p, theta, v, w, 0.03, 150, 0.12, 0.2)
        p, theta = gritsbot_step(p, theta, v, w, dt)
    assert worst < 1e-6, worst
    assert state > 0  # the leader went round


def test_formation_control_agrees_with_the_reference():
    world = sb.load_world(str(WORLDS / "formation_control.yaml"))
    ours, sim = run_swarmbox(world)
    dt = 0.033
    p = np.array([[0.78, 0.13], [0.29, 0.22], [-0.44, 0.49], [-0.34, -0.07], [-0.56, -0.51], [0.37, -0.27]])
    theta = np.array([0.0, 1.0, 2.0, 3.0, -2.0, -1.0])
    d, d_long = 0.5, 1.0
    weights = np.array([[0, d, 0, d_long, 0, d], [d, 0, d, 0, d_long, 0], [0, d, 0, d, 0, d_long],
                        [d_long, 0, d, 0, d, 0], [0, d_long, 0, d, 0, d], [d, 0, d_long, 0, d, 0]])
    worst = 0.0
    for k in range(len(ours)):
        worst = max(worst, np.abs(ours[k] - p).max())
        dxi = np.zeros((6, 2))
        for i in range(6):
            for j in range(6):
                if weights[i, j] > 0:
                    e = p[j] - p[i]
                    dxi[i] += 10 * (e @ e - weights[i, j] ** 2) * e
        norms = np.linalg.norm(dxi, axis=1)
        over = norms > 0.15
        dxi[over] *= (0.15 / norms[over])[:, None]
        dxi = barrier(p, dxi, np.zeros(6), 100, 0.15, 0.2, ARENA)
        # create_si_to_uni_dynamics(linear_velocity_gain=0.5, angular_velocity_limit=π/2)
        v, w = heading_map(theta, dxi, 0.5, math.pi / 2)
        p, theta = gritsbot_step(p, theta, v, w, dt)
    assert worst < 1e-6, worst
    assert sim.summary()["analyses"]["formation"]["formed"]


def test_the_maps_as_numpy_functions():
    rng = np.random.default_rng(4)
    theta = rng.uniform(-3, 3, 50)
    u = rng.normal(size=(50, 2))
    vw = sb.si_to_unicycle(theta, u, 0.05)
    assert np.allclose(vw[:, 0], np.cos(theta) * u[:, 0] + np.sin(theta) * u[:, 1], atol=1e-15)
    assert np.allclose(sb.unicycle_to_si(theta, vw, 0.05), u, atol=1e-12)
    q = sb.projected_points(np.zeros((50, 2)), theta, 0.05)
    assert np.allclose(q, 0.05 * np.stack([np.cos(theta), np.sin(theta)], axis=1))
    with pytest.raises(ValueError, match="projection distance must be > 0"):
        sb.si_to_unicycle(theta, u, 0.0)
    with pytest.raises(ValueError, match="N×2"):
        sb.si_to_unicycle(theta, u[:10], 0.05)
