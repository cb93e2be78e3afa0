"""swarmbox: a 2-D multi-robot simulator (potential fields, consensus, flocking) on Box2D.

    import swarmbox as sb
    w = sb.load_world("worlds/consensus_graph_path.yaml", set={"physics": "euler"})
    sim = sb.Simulation(w)
    summary = sim.run(controller=lambda sim: my_law(sim.positions))

    sb.register_controller("mine", lambda p: my_law_factory(p.number("k", 1.0)))
    sb.Simulation(sb.load_world("my_world.yaml")).run()   # controller: {type: mine, k: 2}

See docs/python.md.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, Dict, Union, cast

from . import _preload  # noqa: F401  (a wheel's libswarmbox, before the extension needs it)
from ._swarmbox import (  # noqa: F401
    ControllerParams,
    _check_run_files,
    LawView,
    NumericalBlowUp,
    Simulation,
    World,
    WorldError,
    __version__ as __version__,  # "as": exported to type checkers, though not in __all__
    compare,
    load_world,
    projected_points,
    register_controller,
    register_metric,
    registered_controllers,
    registered_metrics,
    si_to_unicycle,
    unicycle_to_si,
    unregister_controller,
    sweep,
    unregister_metric,
    world_from_yaml,
)
from . import _notebook, _signatures
from ._notebook import RunSummary, display
from ._types import ControllerFactory, History, Law, LoadedRun, MetricFunction, RunView, Summary

if TYPE_CHECKING:
    import os
    import pathlib


__all__ = [
    "ControllerFactory",
    "ControllerParams",
    "History",
    "Law",
    "load_run",
    "LawView",
    "LoadedRun",
    "MetricFunction",
    "NumericalBlowUp",
    "Simulation",
    "World",
    "WorldError",
    "Yaml",
    "RunSummary",
    "RunView",
    "Summary",
    "compare",
    "display",
    "load_world",
    "projected_points",
    "register_controller",
    "register_metric",
    "registered_controllers",
    "registered_metrics",
    "si_to_unicycle",
    "sweep",
    "unicycle_to_si",
    "unregister_controller",
    "unregister_metric",
    "world_from_yaml",
]


class Yaml(str):
    """A value given as YAML text, read as `--set KEY=VALUE` reads it:
    `set={"network": sb.Yaml("{type: radius, rho: 1.5}")}`. Every other value in `set=` and
    `vary=` is taken as the Python value it is: a `str` is a string (`"run #1"` stays whole), a
    dict a mapping, a list a sequence."""

    __swarmbox_yaml__ = True


def load_run(folder: Union[str, os.PathLike[str]]) -> LoadedRun:
    """A run's folder (what `swarmbox run` or `run(out=...)` wrote) as numpy arrays, the shape
    `Simulation.history()` gives: t (T,), step (T,), positions (T, N, 2), velocities (T, N, 2),
    headings (T, N), speeds (T, N), controls (T, N, 2) for the steps the trajectory holds
    (trajectory.h5 when there is one and h5py is installed, else trajectory.csv); with `summary`
    (the parsed summary.json) and `metrics` (metrics.csv's columns, when the run has one)."""
    import json
    import pathlib

    import numpy as np

    folder = pathlib.Path(folder)
    h5, csv = folder / "trajectory.h5", folder / "trajectory.csv"
    trajectory = h5 if h5.exists() and (_has_h5py() or not csv.exists()) else csv
    # checked first as compare checks a run (every row, bounded reads, no device or endless file),
    # both trajectories where there are two (compare reads the csv: they must agree), then read whole
    robots = _check_run_files(str(folder), str(trajectory))
    if trajectory == h5 and csv.exists():
        _check_run_files(str(folder), str(csv))
    run = _read_trajectory_h5(trajectory) if trajectory == h5 else _read_trajectory_csv(trajectory, robots)
    for key in ("t", "positions", "velocities", "headings", "speeds", "controls"):
        if not np.all(np.isfinite(run[key])):
            raise ValueError(f"cannot read the run in {folder}: {trajectory.name}: its {key} hold a number that is not "
                             "finite (a run stops at its first)")
        if len(run[key]) != len(run["step"]):
            raise ValueError(f"cannot read the run in {folder}: {trajectory.name}: {key} has {len(run[key])} rows "
                             f"for {len(run['step'])} steps")
    run["summary"] = json.loads((folder / "summary.json").read_text())
    metrics = folder / "metrics.csv"
    if metrics.exists():
        table: Any = np.genfromtxt(metrics, delimiter=",", names=True)  # structured: a field per column
        run["metrics"] = {name: np.atleast_1d(table[name]) for name in table.dtype.names}
    return cast(LoadedRun, run)  # the keys and arrays checked above


def _has_h5py() -> bool:
    try:
        import h5py  # type: ignore[import]  # noqa: F401  (h5py has no type stubs: Any to mypy)
    except ImportError:
        return False
    return True


def _read_trajectory_h5(path: pathlib.Path) -> Dict[str, Any]:
    """trajectory.h5 (docs/outputs.md) as load_run's arrays."""
    import numpy as np

    try:
        import h5py
    except ImportError as e:
        raise ImportError(f"{path}: reading trajectory.h5 needs h5py (Debian: python3-h5py)") from e
    with h5py.File(path, "r") as f:
        schema = f.attrs.get("schema")
        if schema not in ("swarmbox-trajectory/2", "swarmbox-trajectory/1"):
            raise ValueError(f"{path}: not a swarmbox trajectory (schema {schema!r})")
        velocities = f["velocity"][:]
        # /2 stores speed only where it is a state (unicycles); an integrator's is ‖v‖, computed
        # as swarmbox does (x² + y², then the square root: the same bits)
        speeds = f["speed"][:] if "speed" in f else np.sqrt(velocities[..., 0] ** 2 + velocities[..., 1] ** 2)
        return {
            "t": f["t"][:],
            "step": f["step"][:],
            "positions": f["position"][:],
            "velocities": velocities,
            "headings": f["heading"][:],
            "speeds": speeds,
            "controls": f["control"][:],
        }


def _read_trajectory_csv(csv: pathlib.Path, robots: int) -> Dict[str, Any]:
    """trajectory.csv, `robots` rows a step, as load_run's arrays."""
    import numpy as np

    with open(csv) as f:
        header = f.readline().strip()
    if header != "step,t,robot,x,y,theta,v,vx,vy,ux,uy":
        raise ValueError(f"{csv}: not a swarmbox trajectory (its header is {header[:60]!r})")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    if len(data) == 0 or len(data) % robots:
        raise ValueError(f"{csv}: {len(data)} rows are not whole steps of {robots} robots")
    steps = data.reshape(-1, robots, 11)
    return {
        "t": steps[:, 0, 1].copy(),
        "step": steps[:, 0, 0].astype(np.int64),
        "positions": steps[:, :, 3:5].copy(),
        "velocities": steps[:, :, 7:9].copy(),
        "headings": steps[:, :, 5].copy(),
        "speeds": steps[:, :, 6].copy(),
        "controls": steps[:, :, 9:11].copy(),
    }


# inspect.signature() and help() for the extension's functions, the notebook display of runs
_signatures.install(globals(), [ControllerParams, LawView, Simulation, World],
                    [n for n in __all__ if n not in ("load_run", "display")])
_notebook.remember_folders(Simulation)
