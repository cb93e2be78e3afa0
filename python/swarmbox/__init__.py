"""swarmbox: a 2-D multi-robot simulator (potential fields, consensus, flocking) on Box2D.

    import swarmbox as sb
    w = sb.load_world("worlds/consensus_graph_path.yaml", set={"physics": "euler"})
    sim = sb.Simulation(w)
    summary = sim.run(controller=lambda sim: my_law(sim.positions))

See docs/python.md.
"""
from ._swarmbox import (  # noqa: F401
    NumericalBlowUp,
    Simulation,
    World,
    WorldError,
    __version__,
    load_world,
    world_from_yaml,
)

__all__ = ["NumericalBlowUp", "Simulation", "World", "WorldError", "load_world", "world_from_yaml"]
