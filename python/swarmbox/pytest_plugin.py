"""A pytest plugin: world files with an `expect:` block become test items, one per seed of the
block, so `pytest worlds/` runs a team's scenarios beside its own tests.

    pytest -p swarmbox.pytest_plugin worlds/            # or, in conftest.py: pytest_plugins = ["swarmbox.pytest_plugin"]
    pytest -p swarmbox.pytest_plugin worlds/ --swarmbox-plugin laws.py --swarmbox-set physics=euler

A scenario fails with every check that failed and what was measured; a world that does not load
fails as a collection error naming its file, line, column and key.
"""
import importlib.util
import pathlib
import sys
from typing import Any, Dict, Iterator, Optional, Union

import pytest

import swarmbox as sb


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("swarmbox")
    group.addoption("--swarmbox-plugin", action="append", default=[], metavar="LAWS.py",
                    help="a Python file registering the laws and metrics the worlds name (repeatable)")
    group.addoption("--swarmbox-set", action="append", default=[], metavar="KEY=VALUE",
                    help="override a key in every world, as swarmbox test --set (repeatable)")


def _overrides(config: pytest.Config) -> Dict[str, Any]:
    pairs: Dict[str, Any] = {}
    for item in config.getoption("--swarmbox-set"):
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise pytest.UsageError(f"--swarmbox-set {item}: expected KEY=VALUE")
        pairs[key] = sb.Yaml(value)  # command-line text: YAML, as --set reads it
    return pairs


def pytest_configure(config: pytest.Config) -> None:
    for path in config.getoption("--swarmbox-plugin"):
        file = pathlib.Path(path).resolve()
        spec = importlib.util.spec_from_file_location(file.stem, file)
        if spec is None or spec.loader is None:
            raise pytest.UsageError(f"--swarmbox-plugin {path}: not a Python file")
        module = importlib.util.module_from_spec(spec)
        sys.modules.setdefault(file.stem, module)
        spec.loader.exec_module(module)


def _has_expectations(path: pathlib.Path) -> bool:
    try:
        with open(path, encoding="utf-8") as f:
            return any(line.startswith("expect:") for line in f)
    except (OSError, UnicodeDecodeError):
        return False


def pytest_collect_file(parent: pytest.Collector, file_path: pathlib.Path) -> Optional["WorldFile"]:
    if file_path.suffix in (".yaml", ".yml") and _has_expectations(file_path):
        world_file: WorldFile = WorldFile.from_parent(parent, path=file_path)
        return world_file
    return None


class WorldFile(pytest.File):
    def collect(self) -> Iterator["Scenario"]:
        world = sb.load_world(str(self.path), set=_overrides(self.config))
        seeds = world.expect["seeds"] if world.expect else []
        if not seeds:
            yield Scenario.from_parent(self, name=self.path.stem, seed=None)
        for seed in seeds:
            yield Scenario.from_parent(self, name=f"{self.path.stem}[seed {seed}]", seed=seed)


class ScenarioFailed(Exception):
    pass


class Scenario(pytest.Item):
    def __init__(self, *, seed: Optional[int], **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.seed = seed

    def runtest(self) -> None:
        overrides = _overrides(self.config)
        if self.seed is not None:
            overrides["seed"] = self.seed
        summary = sb.Simulation(sb.load_world(str(self.path), set=overrides)).run()
        failed = [c for c in summary["expectations"]["checks"] if not c["passed"]]
        if failed:
            raise ScenarioFailed("\n".join(f"{c['check']}: {c['message']}" for c in failed))

    def repr_failure(self, excinfo: pytest.ExceptionInfo[BaseException], style: Any = None) -> Union[str, Any]:
        if isinstance(excinfo.value, ScenarioFailed):
            return f"{self.path}{'' if self.seed is None else f'[seed {self.seed}]'}:\n{excinfo.value}"
        return super().repr_failure(excinfo, style)

    def reportinfo(self) -> Any:
        return self.path, 0, f"scenario {self.name}"
