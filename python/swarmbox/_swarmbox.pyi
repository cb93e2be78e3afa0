"""Type stubs of the pybind11 extension swarmbox._swarmbox, kept by hand beside its bindings
(python/src/*.cpp): tests/python/test_stubs.py fails when a class, function, method, property or
argument name here differs from the built module's. Shapes are in the docstrings: N robots, T
states; arrays are float64 unless said."""
from typing import Any, Callable, Dict, List, Literal, Mapping, NoReturn, Optional, Sequence, Tuple, Union, overload

import numpy as np
from numpy.typing import NDArray

from ._types import (ControllerFactory, Column, Expect, History, MetricFunction, Obstacle, OutputOptions, Path,
                     Rows, Summary, Written)

_Array = NDArray[np.float64]
_Indices = NDArray[np.int64]
# a row of sweep: run, label, each key of vary, seed, the outcome columns, error, verdict
_Row = Dict[str, Any]

__version__: str
_malloc_tuned: bool  # whether importing the module set glibc's malloc thresholds (docs/python.md)


class WorldError(ValueError):
    """A malformed world; str() is the message swarmbox prints."""
    file: str
    line: int  # from 1; 0 when unknown
    column: int
    key: str
    problem: str


class NumericalBlowUp(ArithmeticError):
    """A NaN or infinity stopped the run."""
    step: int
    robot: int


class World:
    """A validated world file, read-only."""
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def physics(self) -> str: ...
    @property
    def n(self) -> int: ...
    @property
    def models(self) -> List[str]: ...
    @property
    def radii(self) -> _Array:
        """(N,)"""
    @property
    def obstacles(self) -> List[Obstacle]: ...
    @property
    def controller(self) -> Dict[str, Any]: ...
    @property
    def network(self) -> Optional[Dict[str, Any]]:
        """None: the world has no network."""
    def adjacency(self) -> Optional[_Array]:
        """(N, N), a_ij > 0: robot i hears robot j; None without a network."""
    @property
    def expect(self) -> Optional[Expect]: ...


def load_world(path: Path, set: Optional[Dict[str, Any]] = None) -> World: ...
def world_from_yaml(text: str, set: Optional[Dict[str, Any]] = None, source: str = "<yaml>") -> World: ...


class Simulation:
    """One run of a world. The state properties are (N, 2) or (N,) read-only views that follow
    the run."""
    def __init__(self, world: World, outputs: Union[None, bool, OutputOptions] = None,
                 record: bool = False) -> None: ...
    def history(self) -> History: ...
    @property
    def positions(self) -> _Array:
        """(N, 2) [m]"""
    @property
    def velocities(self) -> _Array:
        """(N, 2) [m/s]"""
    @property
    def headings(self) -> _Array:
        """(N,) [rad]"""
    @property
    def speeds(self) -> _Array:
        """(N,) [m/s]"""
    @property
    def t(self) -> float: ...
    @property
    def step_index(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def n(self) -> int: ...
    @property
    def steps(self) -> int: ...
    @property
    def done(self) -> bool: ...
    @property
    def world(self) -> World: ...
    def controls(self) -> _Array:
        """(N, 2): the world's own controller at the current state."""
    def step(self, u: Optional[Rows] = None) -> None:
        """u: (N, 2), or None for the world's own controller."""
    def neighbors(self, rho: float) -> Tuple[_Indices, _Indices]:
        """(indptr (N + 1,), indices)"""
    @overload
    def pairs(self, rho: float, *, distances: Literal[False] = False) -> Tuple[_Indices, _Indices]: ...
    @overload
    def pairs(self, rho: float, *, distances: Literal[True]) -> Tuple[_Indices, _Indices, _Array]: ...
    @overload
    def pairs(self, rho: float, *, distances: bool) -> Union[Tuple[_Indices, _Indices],
                                                             Tuple[_Indices, _Indices, _Array]]: ...
    # the keyword-only options are the module's **kwargs: OutputOptions' keys
    def run(self, controller: Optional[Callable[[Simulation], Rows]] = None, out: Optional[Path] = None,
            record: bool = False, *, every: int = ..., format: Union[str, List[str]] = ..., plots: bool = ...,
            frames: bool = ..., video: bool = ..., fps: float = ..., speed: float = ...,
            size: Union[Tuple[int, int], str] = ..., dpi: float = ..., font_scale: float = ..., context: str = ..., svg: bool = ...,
            pdf: bool = ..., unwrap_angles: bool = ...) -> Summary:
        """controller(sim) -> (N, 2) controls."""
    def summary(self) -> Summary: ...
    def write_outputs(self, out: Path, *, every: int = ..., format: Union[str, List[str]] = ..., plots: bool = ...,
                      frames: bool = ..., video: bool = ..., fps: float = ..., speed: float = ...,
                      size: Union[Tuple[int, int], str] = ..., dpi: float = ..., font_scale: float = ..., context: str = ...,
                      svg: bool = ..., pdf: bool = ..., unwrap_angles: bool = ...) -> Written: ...


class ControllerParams:
    """The keys of a registered controller's block; a getter without a default requires its key."""
    @property
    def type(self) -> str: ...
    def has(self, key: str) -> bool: ...
    def number(self, key: str, default: Optional[float] = None) -> float: ...
    def integer(self, key: str, default: Optional[int] = None) -> int: ...
    def point(self, key: str, default: Optional[Tuple[float, float]] = None) -> Tuple[float, float]: ...
    def numbers(self, key: str) -> List[float]: ...
    def text(self, key: str, default: Optional[str] = None) -> str: ...
    def choice(self, key: str, choices: Sequence[str], default: Optional[str] = None) -> str: ...
    def flag(self, key: str, default: bool) -> bool: ...
    def fail(self, key: str, problem: str) -> NoReturn: ...


class LawView:
    """What a registered law or metric sees at step k: copies, valid while it computes."""
    @property
    def positions(self) -> _Array:
        """(N, 2) [m]"""
    @property
    def velocities(self) -> _Array:
        """(N, 2) [m/s]"""
    @property
    def headings(self) -> _Array:
        """(N,) [rad]"""
    @property
    def speeds(self) -> _Array:
        """(N,) [m/s]"""
    @property
    def t(self) -> float: ...
    @property
    def step_index(self) -> int: ...
    @property
    def n(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def world(self) -> World: ...
    def neighbors(self, rho: float) -> Tuple[_Indices, _Indices]:
        """(indptr (N + 1,), indices)"""
    @overload
    def pairs(self, rho: float, *, distances: Literal[False] = False) -> Tuple[_Indices, _Indices]: ...
    @overload
    def pairs(self, rho: float, *, distances: Literal[True]) -> Tuple[_Indices, _Indices, _Array]: ...
    @overload
    def pairs(self, rho: float, *, distances: bool) -> Union[Tuple[_Indices, _Indices],
                                                             Tuple[_Indices, _Indices, _Array]]: ...


def register_controller(name: str, factory: ControllerFactory, replace: bool = False) -> None: ...
def unregister_controller(name: str) -> bool: ...
def registered_controllers() -> List[str]: ...
def register_metric(name: str, f: MetricFunction, replace: bool = False) -> None: ...
def unregister_metric(name: str) -> bool: ...
def registered_metrics() -> List[str]: ...
def _release_python_laws() -> None: ...
def _in_program() -> None: ...

def sweep(world: Path, vary: Mapping[str, Sequence[object]], seeds: Union[None, str, Sequence[int]] = None,
          set: Optional[Dict[str, Any]] = None, out: Optional[Path] = None) -> List[_Row]:
    """vary: a dict {key: [values]}; seeds: a list, or "FIRST:LAST"."""
def compare(folders: Sequence[Path], out: Path, labels: Optional[Sequence[str]] = None) -> Dict[str, Any]: ...
def _check_run_files(folder: Path, trajectory: Path) -> int: ...

def si_to_unicycle(headings: Column, u: Rows, projection_distance: float = 0.05) -> _Array:
    """(N, 2) (v, ω) rows"""
def unicycle_to_si(headings: Column, vw: Rows, projection_distance: float = 0.05) -> _Array:
    """(N, 2) velocities"""
def projected_points(positions: Rows, headings: Column, projection_distance: float = 0.05) -> _Array:
    """(N, 2) points"""
