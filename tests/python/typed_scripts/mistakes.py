"""Calls the stubs must refuse: mypy --strict reports an error on each line marked `# error: CODE`
and nowhere else (tests/python/test_typing.py). Never run."""
import numpy as np

import swarmbox as sb

world = sb.load_world(42)  # error: arg-type
sim = sb.Simulation(sb.load_world("worlds/consensus_graph_path.yaml"), outputs={"plot": False})  # error: arg-type
sim.step("x")  # error: arg-type
sim.run(vidoe=True)  # error: call-arg
summary = sim.run(controller=lambda s: s.positions)
summary["no_such_block"]  # error: typeddict-item
final: float = summary["min_clearance"]  # error: assignment
sim.positions = np.zeros((4, 2))  # error: misc
history = sim.history()
history["positions"] + "s"  # error: operator
i, j, d = sim.pairs(1.0)  # error: misc
sb.register_controller("bad", lambda: 0)  # error: arg-type, misc
sb.register_controller("bad", lambda params: params.number("k"))  # error: arg-type, return-value


def factory(params: sb.ControllerParams) -> sb.Law:
    k = params.number(key="k", fallback=1.0)  # error: call-arg
    return lambda sim: k * sim.positions


sb.register_metric("bad", lambda sim: "x")  # error: arg-type, return-value
