"""Assertions for tests written in Python, on what a run concluded (the summary dict that
`Simulation.run()` and `summary()` return, or a Simulation):

    summary = sb.Simulation(sb.load_world("worlds/unicycle_point_obstacle.yaml")).run()
    assert_no_collision(summary)
    assert_reaches(summary, within=4.0)
    assert_expectations(summary)          # every check of the world's expect: block
"""
from typing import Optional, Union

from ._swarmbox import Simulation
from ._types import Summary


def _summary(run: Union[Summary, Simulation]) -> Summary:
    return run.summary() if isinstance(run, Simulation) else run


def assert_no_collision(run: Union[Summary, Simulation]) -> None:
    """No contact episode over the run."""
    c = _summary(run)["collisions"]
    assert c["count"] == 0, (f"{c['count']} contact episodes ({c['robot_robot']} robot-robot, "
                             f"{c['robot_obstacle']} robot-obstacle"
                             + (f", {c['robot_wall']} robot-wall" if "robot_wall" in c else "")
                             + f"), the first at t = {c['first_time']} s")


def assert_reaches(run: Union[Summary, Simulation], within: Optional[float] = None) -> None:
    """Every robot reached the goal (within its tolerance), by `within` seconds when given."""
    goal = _summary(run).get("goal")
    assert goal is not None, "the run has no navigation analysis: no goal to reach"
    assert goal["reached"], f"not every robot reached the goal: {goal['final_distance']} m from it at the end"
    if within is not None:
        at = goal["time_reached"]  # a number once every robot reached it
        assert at is not None and at <= within, f"the last robot reached the goal at t = {at} s, after {within} s"


def assert_expectations(run: Union[Summary, Simulation]) -> None:
    """Every check of the world's expect: block held."""
    e = _summary(run).get("expectations")
    assert e is not None, "the world has no expect: block"
    failed = [f"{c['check']}: {c['message']}" for c in e["checks"] if not c["passed"]]
    assert not failed, "\n".join(failed)
