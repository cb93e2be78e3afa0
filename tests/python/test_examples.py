"""The lab's three parts written in numpy (examples/python) against swarmbox's built-in laws, in
physics: euler. At every state of the student's run their controls equal the built-in law's at the
same state, and their trajectory (positions and velocities) equals the built-in run's, to 1e-12."""
import numpy as np
import pytest

import consensus
import flocking
import potential_field
import swarmbox as sb
from conftest import world_path

TOLERANCE = 1e-12


def lockstep(world, law, defined=None):
    """Runs the student's law and the built-in one side by side; returns the largest difference of
    the controls at the same state (relative to max(1, |u|), over the robots `defined` says the law
    is defined for), and of positions and velocities between the two runs."""
    builtin, student = sb.Simulation(world), sb.Simulation(world)
    worst_u = worst_state = 0.0
    while not builtin.done:
        u_student, u_builtin = law(student), student.controls()
        rows = defined(student) if defined else slice(None)
        difference = np.abs(u_student - u_builtin)[rows] / np.maximum(1.0, np.abs(u_builtin[rows]))
        worst_u = max(worst_u, difference.max(initial=0.0))
        builtin.step()
        student.step(u_student)
        for a, b in ((builtin.positions, student.positions), (builtin.velocities, student.velocities)):
            worst_state = max(worst_state, np.max(np.abs(a - b)))
    assert student.done and student.step_index == world.steps
    return worst_u, worst_state


def direction_defined(sim):
    """The tracker steers towards the direction of -grad U. Near the minimum grad U is a sum of
    terms of about 0.1 cancelling out, so its direction carries a rounding error of about
    1e-17 / |grad U| (all noise for a robot at rest there): compare where |grad U| > 1e-3, where
    that error is below 1e-13."""
    return np.linalg.norm(potential_field.gradient(sim, sim.positions), axis=1) > 1e-3


@pytest.mark.parametrize("name", ["single_integrator_point_obstacle.yaml", "unicycle_point_obstacle.yaml",
                                  "unicycle_point_obstacle_backwards.yaml", "unicycle_circular_obstacle.yaml",
                                  "unicycle_two_obstacles.yaml", "unicycle_strong_repulsion.yaml"])
def test_potential_field_law_matches_the_builtin(name):
    world = sb.load_world(world_path(name), set={"physics": "euler", "time.duration": 15})
    worst_u, worst_state = lockstep(world, potential_field.law_for(world), direction_defined)
    assert worst_u < TOLERANCE and worst_state < TOLERANCE, (worst_u, worst_state)


@pytest.mark.parametrize("law", [consensus.sum_form, consensus.laplacian_form])
@pytest.mark.parametrize("name", ["consensus_graph_path.yaml", "consensus_graph_star.yaml",
                                  "consensus_digraph_leader.yaml", "consensus_all_to_all_50.yaml"])
def test_consensus_laws_match_the_builtin(name, law):
    world = sb.load_world(world_path(name), set={"time.duration": 5})
    worst_u, worst_state = lockstep(world, law)
    assert worst_u < TOLERANCE and worst_state < TOLERANCE, (worst_u, worst_state)


@pytest.mark.parametrize("name", ["flocking_radius.yaml", "flocking_swarm_1000.yaml"])
def test_flocking_law_over_the_grid_neighbours_matches_the_builtin(name):
    world = sb.load_world(world_path(name), set={"physics": "euler", "time.duration": 10})
    worst_u, worst_state = lockstep(world, flocking.flocking)
    assert worst_u < TOLERANCE and worst_state < TOLERANCE, (worst_u, worst_state)


def test_the_comparison_can_fail():
    """A student's sign error is caught: the check is not vacuous."""
    world = sb.load_world(world_path("consensus_graph_path.yaml"), set={"time.duration": 1})
    worst_u, worst_state = lockstep(world, lambda sim: -consensus.laplacian_form(sim))
    assert worst_u > 1.0 and worst_state > 1.0
