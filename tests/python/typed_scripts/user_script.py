"""A user's script written with types: tests/python/test_typing.py checks it with mypy --strict
against swarmbox's stubs, then runs it (so the types describe what the module really returns).

    PYTHONPATH=build/python /usr/bin/python3 tests/python/typed_scripts/user_script.py worlds/consensus_graph_path.yaml
"""
import sys
import tempfile
from typing import Dict, List

import numpy as np
import numpy.typing as npt

import swarmbox as sb
from swarmbox.testing import assert_no_collision

Array = npt.NDArray[np.float64]


def toward_centroid(sim: sb.RunView) -> Array:
    """u_i = p̄ - p_i: a law for run(controller=...) and for a registered name alike."""
    centroid: Array = sim.positions.mean(axis=0)  # numpy types mean() as Any: say what it is
    return centroid - sim.positions


def pursuit(params: sb.ControllerParams) -> sb.Law:
    """The factory of {type: typed_pursuit, k}: its keys read here, the law returned."""
    k = params.number("k", 1.0)
    if k <= 0:
        params.fail("k", "must be > 0")
    return lambda sim: k * (np.roll(sim.positions, -1, axis=0) - sim.positions)


class Rendezvous:
    """A law as an object, reporting a metric of its own."""
    metric_names: List[str] = ["radius"]

    def compute(self, sim: sb.LawView) -> Array:
        return toward_centroid(sim)

    def metrics(self, sim: sb.LawView) -> Dict[str, float]:
        return {"radius": float(np.linalg.norm(sim.positions - sim.positions.mean(axis=0), axis=1).max())}


def spread(sim: sb.LawView) -> float:
    return float(np.ptp(sim.positions, axis=0).max())


sb.register_controller("typed_pursuit", pursuit, replace=True)
sb.register_controller("typed_rendezvous", lambda params: Rendezvous(), replace=True)
sb.register_metric("typed_spread", spread, replace=True)

world = sb.load_world(sys.argv[1], set={"time.duration": 2.0, "physics": "euler"})
sim = sb.Simulation(world, record=True)
summary: sb.Summary = sim.run(controller=toward_centroid)
history: sb.History = sim.history()
positions: Array = history["positions"]  # (T, N, 2)
assert positions.shape == (world.steps + 1, world.n, 2)
assert summary["controller"] == "python: toward_centroid" and summary["world"]["name"] == world.name
assert summary["swarmbox_version"] == sb.__version__
assert_no_collision(summary)
consensus = summary.get("consensus")
if consensus is not None:  # the world's network implies the consensus analysis
    rate = consensus["measured"]["rate"]
    print("rate", "not measured" if rate is None else f"{rate:.3f}/s", "at", consensus["measured"]["final_centroid"])

# the laws by name, and the neighbour queries a law may use
for law in ("typed_pursuit", "typed_rendezvous"):
    named = sb.world_from_yaml(f"""
time: {{dt: 0.05, duration: 1}}
physics: euler
robots:
  - {{model: single_integrator, radius: 0, count: 4, position: {{uniform: {{min: [-2, -2], max: [2, 2]}}}}}}
controller: {{type: {law}, {'k: 2' if law == 'typed_pursuit' else ''}}}
metrics: [typed_spread]
""")
    step = sb.Simulation(named)
    indptr, indices = step.neighbors(5.0)
    i, j, d = step.pairs(5.0, distances=True)
    assert len(indptr) == named.n + 1 and len(i) == len(j) == len(d)
    result = step.run()
    final = result["metrics"]["typed_spread"]["final"]
    print(law, "spread at the end:", "none" if final is None else f"{final:.3g} m")

# a run's folder read back, and a world that does not load
with tempfile.TemporaryDirectory() as folder:
    sb.Simulation(world).run(out=folder, plots=False)
    loaded: sb.LoadedRun = sb.load_run(folder)
    assert loaded["positions"].shape == positions.shape and loaded["summary"]["steps"] == world.steps
try:
    sb.world_from_yaml("robots: [")
except sb.WorldError as e:
    print(f"line {e.line}, column {e.column}: {e.problem}")

sb.unregister_controller("typed_pursuit")
sb.unregister_controller("typed_rendezvous")
sb.unregister_metric("typed_spread")
