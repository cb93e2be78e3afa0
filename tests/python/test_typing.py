"""The package's types hold: mypy --strict passes on examples/python, on a typed user's script
(which then runs) and on the package itself, and reports each deliberate mistake of
typed_scripts/mistakes.py; the TypedDicts (python/swarmbox/_types.py) have the keys
docs/summary.schema.json requires and describes, and what real runs return has the keys and
types they declare."""
import importlib.util
import json
import os
import pathlib
import re
import subprocess
import sys
import typing

import numpy as np
import numpy.typing
import pytest

import swarmbox as sb
from conftest import SOURCE, world_path
from swarmbox import _types

SCRIPTS = pathlib.Path(__file__).parent / "typed_scripts"
SCHEMA = json.loads((SOURCE / "docs" / "summary.schema.json").read_text())


# ---- mypy --strict --------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def mypy(tmp_path_factory):
    """mypy --strict FILES... against this swarmbox (its folder on MYPYPATH): (exit status, output).
    One cache for the module's calls: numpy's stubs are read once."""
    if importlib.util.find_spec("mypy") is None:
        pytest.skip("mypy is not installed (Debian: python3-mypy): the stubs are not type-checked")
    cache, cwd = tmp_path_factory.mktemp("mypy_cache"), tmp_path_factory.mktemp("mypy_cwd")
    env = dict(os.environ, MYPYPATH=str(pathlib.Path(sb.__file__).parent.parent))

    def run(*args):
        done = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--show-error-codes", "--no-error-summary",
                               f"--cache-dir={cache}", *map(str, args)],
                              capture_output=True, text=True, env=env, cwd=cwd)  # away from python/swarmbox
        return done.returncode, done.stdout + done.stderr
    return run


def test_mypy_strict_passes_on_the_examples_a_typed_script_and_the_package(mypy):
    package = pathlib.Path(sb.__file__).parent  # every module of it, the stubs included
    status, output = mypy(*sorted((SOURCE / "examples" / "python").glob("*.py")), SCRIPTS / "user_script.py", package)
    assert status == 0, output


def test_mypy_strict_reports_each_mistake(mypy):
    # the lines marked `# error: CODE, ...`, with those codes, and no other line
    expected = {}
    for number, line in enumerate((SCRIPTS / "mistakes.py").read_text().splitlines(), 1):
        marked = re.search(r"  # error: ([a-z-]+(?:, [a-z-]+)*)$", line)
        if marked:
            expected[number] = set(marked.group(1).split(", "))
    status, output = mypy(SCRIPTS / "mistakes.py")
    reported = {}
    for number, code in re.findall(r"mistakes\.py:(\d+): error: .*\[([a-z-]+)\]$", output, re.M):
        reported.setdefault(int(number), set()).add(code)
    assert status == 1 and reported == expected, output


def test_the_typed_script_runs(tmp_path):
    done = subprocess.run([sys.executable, str(SCRIPTS / "user_script.py"), world_path("consensus_graph_path.yaml")],
                          capture_output=True, text=True, cwd=tmp_path, env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    assert "typed_rendezvous spread at the end" in done.stdout


# ---- the TypedDicts against the schema and real runs -------------------------------------------------

def no_problems(problems):
    assert not problems, "\n".join(problems)


def hints(typed_dict):
    # _types.py keeps its annotations as text; numpy and the classes they name, for evaluating them
    names = {"np": np, "NDArray": numpy.typing.NDArray, "LawView": sb.LawView, "Simulation": sb.Simulation,
             "ControllerParams": sb.ControllerParams}
    return typing.get_type_hints(typed_dict, vars(_types), names)


def strip_optional(hint):
    args = typing.get_args(hint)
    if typing.get_origin(hint) is typing.Union and type(None) in args:
        rest = [a for a in args if a is not type(None)]
        return rest[0] if len(rest) == 1 else typing.Union[tuple(rest)]
    return hint


def value_problems(value, hint, where):
    """How value differs from the type hint, one line each (Any: anything)."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if hint is typing.Any:
        return []
    if typing.is_typeddict(hint):
        if not isinstance(value, dict):
            return [f"{where}: {type(value).__name__}, not a dict"]
        declared = hints(hint)
        out = [f"{where}.{k}: missing" for k in sorted(hint.__required_keys__ - value.keys())]
        out += [f"{where}.{k}: not declared in {hint.__name__}" for k in sorted(value.keys() - declared.keys())]
        for k in sorted(value.keys() & declared.keys()):
            out += value_problems(value[k], declared[k], f"{where}.{k}")
        return out
    if origin is typing.Union:  # the problems of the member it comes closest to, None last
        each = sorted((len(p), a is type(None), p) for a in args for p in [value_problems(value, a, where)])
        return each[0][2]
    if origin is typing.Literal:
        return [] if value in args else [f"{where}: {value!r}, not one of {args}"]
    if origin is np.ndarray:
        dtype = typing.get_args(args[1])[0]
        ok = isinstance(value, np.ndarray) and value.dtype == dtype
        return [] if ok else [f"{where}: {type(value).__name__} {getattr(value, 'dtype', '')}, not an array of {dtype}"]
    if origin in (list, tuple, dict):
        if not isinstance(value, origin):
            return [f"{where}: {type(value).__name__}, not a {origin.__name__}"]
        if origin is dict:
            return [p for k, v in value.items() for p in value_problems(v, args[1], f"{where}[{k!r}]")]
        if origin is tuple and len(value) != len(args):
            return [f"{where}: {len(value)} items, not {len(args)}"]
        items = zip(value, args) if origin is tuple else ((v, args[0]) for v in value)
        return [p for i, (v, a) in enumerate(items) for p in value_problems(v, a, f"{where}[{i}]")]
    if hint is float:  # an int is a float to a type checker; a bool is not a number here
        number = isinstance(value, (int, float)) and not isinstance(value, bool)
        return [] if number else [f"{where}: {value!r}, not a float"]
    if isinstance(value, hint) and not (hint is int and isinstance(value, bool)):
        return []
    return [f"{where}: {type(value).__name__} {value!r:.60}, not {hint.__name__}"]


JSON_TYPES = {str: "string", int: "integer", float: "number", bool: "boolean", type(None): "null", list: "array",
              tuple: "array", dict: "object"}


def json_types(hint):
    """The JSON types a hint allows (None: any)."""
    origin = typing.get_origin(hint)
    if hint is typing.Any:
        return None
    if origin is typing.Union:
        each = [json_types(a) for a in typing.get_args(hint)]
        return None if None in each else set().union(*each)
    if origin is typing.Literal:
        return {JSON_TYPES[type(a)] for a in typing.get_args(hint)}
    if typing.is_typeddict(hint):
        return {"object"}
    return {JSON_TYPES[origin or hint]}


def resolved(node):
    return SCHEMA["$defs"][node["$ref"].rsplit("/", 1)[1]] if "$ref" in node else node


def schema_types(node):
    """The JSON types a schema node allows."""
    node = resolved(node)
    if "oneOf" in node:
        return {t for option in node["oneOf"] for t in schema_types(option)}
    if "const" in node or "enum" in node:
        return {JSON_TYPES[type(v)] for v in node.get("enum", [node.get("const")])}
    kind = node.get("type", [])
    return {kind} if isinstance(kind, str) else set(kind)


def schema_problems(node, hint, where):
    """How a TypedDict (or a hint within one) differs from the schema's node for it: the same
    required keys, every key the schema describes declared, each with the same JSON types."""
    node, out = resolved(node), []
    wanted, allowed = schema_types(node), json_types(hint)
    if wanted and allowed is not None and wanted != allowed:
        out.append(f"{where}: the schema says {sorted(wanted)}, the type {sorted(allowed)}")
    hint = strip_optional(hint)
    if "oneOf" in node:  # null or an object: the object's keys
        node = next((resolved(o) for o in node["oneOf"] if "properties" in resolved(o)), node)
    if typing.is_typeddict(hint):
        declared = hints(hint)
        if set(node.get("required", [])) != set(hint.__required_keys__):
            out.append(f"{where}: required {sorted(node.get('required', []))} in the schema, "
                       f"{sorted(hint.__required_keys__)} in {hint.__name__}")
        for key, child in node.get("properties", {}).items():
            if key not in declared:
                out.append(f"{where}.{key}: in the schema, not in {hint.__name__}")
            else:
                out += schema_problems(child, declared[key], f"{where}.{key}")
    elif typing.get_origin(hint) is dict and isinstance(node.get("additionalProperties"), dict):
        out += schema_problems(node["additionalProperties"], typing.get_args(hint)[1], f"{where}[*]")
    elif typing.get_origin(hint) is list and "items" in node:
        out += schema_problems(node["items"], typing.get_args(hint)[0], f"{where}[*]")
    return out


def test_the_summarys_typeddicts_follow_the_schema():
    no_problems(schema_problems(SCHEMA, sb.Summary, "summary"))


def test_the_schema_check_finds_a_key_left_out(monkeypatch):
    # the check above, shown to fail: a key the schema describes, dropped from the type
    monkeypatch.setitem(SCHEMA["properties"]["goal"]["properties"], "overshoot", {"type": "number"})
    assert schema_problems(SCHEMA, sb.Summary, "summary") == ["summary.goal.overshoot: in the schema, not in Goal"]


WORLDS = sorted((SOURCE / "worlds").rglob("*.yaml"))


@pytest.mark.parametrize("path", WORLDS, ids=lambda p: str(p.relative_to(SOURCE / "worlds")))
def test_every_shipped_worlds_summary_has_the_declared_keys_and_types(path):
    world = sb.load_world(str(path))
    steps = max(1, min(world.steps, 40))  # a few steps: the blocks, not the numbers (as test_summary_schema)
    sim = sb.Simulation(sb.load_world(str(path), set={"time.duration": steps * world.dt}))
    no_problems(value_problems(sim.run(), sb.Summary, "summary"))
    for obstacle in world.obstacles:
        no_problems(value_problems(obstacle, _types.Obstacle, "obstacle"))
    if world.expect is not None:
        no_problems(value_problems(world.expect, _types.Expect, "expect"))


def test_history_written_and_load_run_have_the_declared_keys_and_types(tmp_path):
    sb.register_metric("typing_spread", lambda sim: float(np.ptp(sim.positions)), replace=True)
    try:
        world = sb.load_world(world_path("consensus_graph_path.yaml"),
                              set={"time.duration": 1, "metrics": ["typing_spread"]})
        sim = sb.Simulation(world, outputs={"plots": False}, record=True)
        summary = sim.run(controller=lambda s: -s.positions)  # not the world's law: world_controller
        assert summary["world_controller"]["used"] is False
        no_problems(value_problems(sim.history(), sb.History, "history"))
        no_problems(value_problems(sim.write_outputs(tmp_path / "run"), _types.Written, "written"))
        loaded = sb.load_run(tmp_path / "run")
        assert sorted(loaded["metrics"]) == ["disagreement", "t", "typing_spread"]
        no_problems(value_problems(loaded, sb.LoadedRun, "load_run"))
        no_problems(value_problems(summary, sb.Summary, "summary"))
    finally:
        sb.unregister_metric("typing_spread")


def test_the_value_check_finds_a_wrong_key_or_type():
    # the check above, shown to fail
    summary = {"world": {"name": "w", "file": "f", "seed": 1.5}, "extra": 1}
    problems = value_problems(summary, sb.Summary, "s")
    assert "s.world.seed: float 1.5, not int" in problems and "s.extra: not declared in Summary" in problems
    assert "s.collisions: missing" in problems
