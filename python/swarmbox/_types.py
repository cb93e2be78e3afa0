"""The types of what swarmbox hands back and takes in, for type checkers (mypy --strict) and
readers: summary.json (Summary), Simulation.history() (History), sb.load_run (LoadedRun), and the
shapes of laws, their factories and metrics. Exported as sb.Summary, sb.History, sb.Law, ...

Each TypedDict's required keys are those docs/summary.schema.json requires (the rest may be
absent); tests/python/test_typing.py checks them against the schema and real runs. Written for
Python 3.9 (requires-python): required and optional keys as two classes, no NotRequired."""
from __future__ import annotations  # annotations stay text: numpy.typing is not imported at run time

import os
import pathlib
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Literal, Optional, Protocol, Sequence, SupportsFloat
from typing import Tuple, TypedDict, Union

if TYPE_CHECKING:
    import numpy as np
    from numpy.typing import NDArray

    from ._swarmbox import ControllerParams, LawView, Simulation

# A path: str, bytes or any os.PathLike, as the module's std::filesystem::path arguments take.
Path = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]
# (N, 2) numbers, e.g. controls: an array of any real dtype, or a list of [x, y] rows.
Rows = Union["NDArray[np.number[Any]]", Sequence[Sequence[float]]]
# (N,) numbers: an array or a list.
Column = Union["NDArray[np.number[Any]]", Sequence[float]]


class LawObject(Protocol):
    """A law as an object: compute(sim) -> (N, 2). It may also have metrics(sim) -> {name:
    number} and metric_names (a list of those names), which the module reads when present."""

    def compute(self, sim: LawView, /) -> Rows: ...


# What a registered law is: f(sim) -> (N, 2) controls, or an object with compute(sim).
Law = Union[Callable[["LawView"], Rows], LawObject]
# register_controller's factory: the world's block (ControllerParams) in, the law out.
ControllerFactory = Callable[["ControllerParams"], Law]
# register_metric's f(sim) -> number, measured at every step.
MetricFunction = Callable[["LawView"], SupportsFloat]
# What a law is handed: the Simulation itself (run(controller=f)) or a LawView (a registered law).
RunView = Union["Simulation", "LawView"]


# ---- World ---------------------------------------------------------------------------------------

class Obstacle(TypedDict):
    center: Tuple[float, float]
    radius: float


class Expect(TypedDict):
    checks: List[str]  # the checks' names
    seeds: List[int]  # empty: the world's own seed


# ---- Simulation: its options, history() and write_outputs() ----------------------------------------

class OutputOptions(TypedDict, total=False):
    """Simulation(world, outputs={...}): what is recorded, as the swarmbox run flags say."""
    every: int
    format: Union[str, List[str]]  # "csv", "hdf5", "csv,hdf5" or a list of them
    plots: bool
    frames: bool
    video: bool
    fps: float
    speed: float
    size: Union[Tuple[int, int], str]  # (w, h) or "WxH" in pixels, or "3.35x2.2in" in inches at the dpi
    dpi: float
    font_scale: float
    context: str  # "paper", "notebook" (the default) or "talk": the type sizes, as seaborn's contexts
    svg: bool
    pdf: bool
    unwrap_angles: bool


class _History(TypedDict):
    t: NDArray[np.float64]  # (T,)
    positions: NDArray[np.float64]  # (T, N, 2)
    velocities: NDArray[np.float64]  # (T, N, 2)
    headings: NDArray[np.float64]  # (T, N)
    controls: NDArray[np.float64]  # (T, N, 2)


class History(_History, total=False):
    """Simulation.history(): every state so far. metrics (when the run measures any): metrics.csv's
    columns, "t" and each series, (M,) arrays."""
    metrics: Dict[str, NDArray[np.float64]]


class _LoadedRun(TypedDict):
    t: NDArray[np.float64]  # (T,)
    step: NDArray[np.int64]  # (T,)
    positions: NDArray[np.float64]  # (T, N, 2)
    velocities: NDArray[np.float64]  # (T, N, 2)
    headings: NDArray[np.float64]  # (T, N)
    speeds: NDArray[np.float64]  # (T, N)
    controls: NDArray[np.float64]  # (T, N, 2)
    summary: Summary


class LoadedRun(_LoadedRun, total=False):
    """sb.load_run(folder): the run's trajectory as History's arrays, with step and speeds, its
    summary.json, and metrics.csv's columns when it has one."""
    metrics: Dict[str, NDArray[np.float64]]


class Written(TypedDict):
    """write_outputs(): the paths written; None where that output was not asked for."""
    trajectory: pathlib.Path
    trajectory_h5: Optional[pathlib.Path]
    summary: pathlib.Path
    figures: List[pathlib.Path]
    frames: int  # how many video frames were drawn
    video: Optional[pathlib.Path]
    world: Optional[pathlib.Path]
    report: Optional[pathlib.Path]
    details: List[pathlib.Path]  # the other files: metrics.csv, robots.csv, contacts.csv, ...


# ---- summary.json (docs/outputs.md says what each number means) ------------------------------------

Point = List[float]  # [x, y]


class RunWorld(TypedDict):
    name: str
    file: str
    seed: int


class _RobotListing(TypedDict):
    count: int
    file: str  # robots.csv: every robot, at any N


class RobotListing(_RobotListing, total=False):
    list: List[Dict[str, Any]]  # one entry per robot, up to 1,000 robots


class _Collisions(TypedDict):
    count: int  # contact episodes
    robot_obstacle: int
    robot_robot: int
    first_time: Optional[float]
    pair_count: int
    pairs: List[Dict[str, Any]]


class Collisions(_Collisions, total=False):
    robot_wall: int  # worlds with walls
    pairs_listed: str
    pairs_file: str
    box2d: Dict[str, Any]  # physics: box2d: its own contact events beside the geometry's


class _Closest(TypedDict):
    min: float  # the clearance [m]
    step: int
    time: float


class Closest(_Closest, total=False):
    """The closest approach of one kind, and between what: robot and obstacle, robot and wall, or robots."""
    robot: int
    obstacle: int
    wall: int
    robots: List[int]


class _Clearance(TypedDict):
    robot_obstacle: Optional[Closest]
    robot_robot: Optional[Closest]


class Clearance(_Clearance, total=False):
    robot_wall: Optional[Closest]


class _WorldController(TypedDict):
    type: str
    used: Literal[False]  # the block is there when the world's law did not drive the run
    note: str


class WorldController(_WorldController, total=False):
    params: Dict[str, Any]


class _Safety(TypedDict):
    filter: str
    steps: int
    inputs_changed: int
    infeasible: int


class Safety(_Safety, total=False):
    form: str
    gain: float
    safety_radius: float
    magnitude_limit: Union[float, str]  # "none" when unbounded
    boundary: Any
    pair_cutoff: Union[float, str]  # "all pairs" when there is none
    steps_changed: int
    fraction_changed: float
    mean_change: float
    max_change: float
    max_change_at: Dict[str, Any]
    first_infeasible: Dict[str, Any]


class Goal(TypedDict):
    position: Point
    tolerance: float
    final_distance: float
    reached: bool
    time_reached: Optional[float]
    at_equilibrium: bool
    stalled_away_from_goal: List[Dict[str, Any]]
    stalled_count: int
    verdicts: List[str]
    robots: RobotListing


class _Arrival(TypedDict):
    reached: int
    of: int
    robots: List[Dict[str, Any]]


class Arrival(_Arrival, total=False):
    tolerance: float
    time_all_reached: Optional[float]
    max_final_error: float
    heading_tolerance: float


class _Flocking(TypedDict):
    initial_velocity_disagreement: float
    final_velocity_disagreement: float
    predicted_velocity: Optional[Point]
    final_mean_velocity: Point
    final_components: int


class Flocking(_Flocking, total=False):
    initial_mean_velocity: Point
    velocity_error: Optional[float]
    time_aligned: Optional[float]
    cohesion_radius: float
    min_separation: Optional[float]
    min_separation_final: Optional[float]
    min_separation_last_quarter: Optional[float]
    packed_by_contact: bool
    packed_since: Optional[float]
    contact_distance: float
    max_components: int
    tracking_error: Optional[float]
    steady_state_error: Optional[float]
    centroid_path_radius: Optional[float]
    predicted_path_radius: Optional[float]
    predictions_for_comparison: Any
    fragmented: Optional[Dict[str, Any]]  # None when the flock ended whole
    lattice: Dict[str, Any]
    goal: Dict[str, Any]
    network_conditions: str


class _Graph(TypedDict):
    N: int
    directed: bool
    convention: str
    eigenvalues: List[List[float]]  # [real, imaginary] each


class Graph(_Graph, total=False):
    adjacency: List[List[float]]  # A, D and L up to 50 robots
    degree: List[List[float]]
    laplacian: List[List[float]]
    matrices: str  # above 50 robots: says they are omitted
    eigenvalues_listed: str
    largest_eigenvalue: float
    algebraic_connectivity: Optional[float]
    components: Any  # lists of robots, or {count, sizes} for big swarms
    strongly_connected_components: Any
    spanning_tree: bool
    roots: List[int]


class _ConsensusPredicted(TypedDict):
    points: List[Point]
    rate_discrete: Optional[float]


class ConsensusPredicted(_ConsensusPredicted, total=False):
    kind: str  # "point", "per_component" or "none"
    explanation: str
    groups: Any
    rate_continuous: Optional[float]
    step_factor: Optional[float]
    stable: bool
    dt_bound: Optional[float]
    for_comparison: Any


class _ConsensusMeasured(TypedDict):
    rate: Optional[float]
    fit_window: Optional[List[float]]


class ConsensusMeasured(_ConsensusMeasured, total=False):
    final_centroid: Point
    final_points: List[Point]
    point_error: float
    initial_disagreement: float
    final_disagreement: float
    time_to_consensus: Optional[float]
    blocked: bool
    blocked_at: Optional[float]
    blocked_since: Optional[float]
    rate_comparable: bool
    rate_not_comparable_because: Optional[str]
    rate_not_comparable_label: Optional[str]
    measured_ahead: float
    split: Optional[Dict[str, Any]]  # None when a radius network held together
    network_changed: Optional[Dict[str, Any]]  # None when its links stayed those of t = 0


class _Consensus(TypedDict):
    predicted: ConsensusPredicted
    measured: ConsensusMeasured


class Consensus(_Consensus, total=False):
    initial_centroid: Point
    network_conditions: str


class _MetricSummary(TypedDict):
    source: str
    final: Optional[float]  # None: the run measured nothing (it failed before its first step)
    min: Optional[float]
    max: Optional[float]
    mean: Optional[float]
    steps: int


class MetricSummary(_MetricSummary, total=False):
    time_of_min: Optional[float]
    time_of_max: Optional[float]


class Check(TypedDict):
    check: str
    passed: bool
    message: str


class Expectations(TypedDict):
    passed: bool
    checks: List[Check]


class Finding(TypedDict):
    """An analysis's own verdict as data: its statements are its lines in verdicts."""
    analysis: str  # navigation, arrival, formation, consensus or flocking
    outcome: str  # reached, not_reached, split, blocked, aligned, fragmented, formed, ...
    achieved: bool
    statements: List[str]
    shortfall: Optional[str]  # what fell short, in a phrase; None when achieved
    assumptions: List[str]


class _Summary(TypedDict):
    swarmbox_version: str
    schema_version: int
    world: RunWorld
    physics: Literal["box2d", "euler"]
    dt: float
    duration: float
    steps: int
    robots: RobotListing
    collisions: Collisions
    min_clearance: Optional[float]
    clearance: Clearance
    controller: str  # what drove the run: a law's type, "python: f", "caller's controls"
    controller_params: Optional[Dict[str, Any]]  # None when the world's law did not drive it
    warnings: List[str]


class Summary(_Summary, total=False):
    """summary.json as a dict: what Simulation.run() and summary() return (docs/summary.schema.json).
    The analyses' blocks are there when they apply: goal for navigation, consensus and graph for
    consensus, flocking, arrival, safety, metrics (each metric's final, min, max, mean), expectations
    (the world's expect: block)."""
    world_controller: WorldController
    safety: Safety
    goal: Goal
    arrival: Arrival
    flocking: Flocking
    graph: Graph
    consensus: Consensus
    imperfections: str
    metrics: Dict[str, MetricSummary]
    analyses: Dict[str, Any]  # registered analyses' own blocks
    expectations: Expectations
    verdicts: List[str]
    findings: List[Finding]
