"""swarmbox: a 2-D multi-robot simulator (potential fields, consensus, flocking) on Box2D.

    import swarmbox as sb
    w = sb.load_world("worlds/consensus_graph_path.yaml", set={"physics": "euler"})
    sim = sb.Simulation(w)
    summary = sim.run(controller=lambda sim: my_law(sim.positions))

    sb.register_controller("mine", lambda p: my_law_factory(p.number("k", 1.0)))
    sb.Simulation(sb.load_world("my_world.yaml")).run()   # controller: {type: mine, k: 2}

See docs/python.md.
"""
from ._swarmbox import (  # noqa: F401
    ControllerParams,
    LawView,
    NumericalBlowUp,
    Simulation,
    World,
    WorldError,
    __version__,
    load_world,
    register_controller,
    registered_controllers,
    unregister_controller,
    world_from_yaml,
)

__all__ = [
    "ControllerParams",
    "LawView",
    "NumericalBlowUp",
    "Simulation",
    "World",
    "WorldError",
    "load_world",
    "register_controller",
    "registered_controllers",
    "unregister_controller",
    "world_from_yaml",
]
