"""summary.json against its JSON Schema (docs/summary.schema.json), for every shipped world, short
runs of each: every block a world can produce keeps the documented shape, at any N."""
import json
import pathlib

import pytest

import swarmbox as sb
from conftest import SOURCE

jsonschema = pytest.importorskip("jsonschema")

SCHEMA = json.loads((SOURCE / "docs" / "summary.schema.json").read_text())
WORLDS = sorted(p for p in (SOURCE / "worlds").rglob("*.yaml"))


def test_the_schema_is_itself_valid():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)


@pytest.mark.parametrize("path", WORLDS, ids=lambda p: str(p.relative_to(SOURCE / "worlds")))
def test_every_shipped_worlds_summary_follows_the_schema(path):
    world = sb.load_world(str(path))
    steps = max(1, min(world.steps, 40))  # a few steps: the blocks, not the numbers, are checked
    world = sb.load_world(str(path), set={"time.duration": steps * world.dt})
    sim = sb.Simulation(world)
    sim.run()
    summary = sim.summary()
    jsonschema.validate(summary, SCHEMA, cls=jsonschema.Draft202012Validator)
    assert summary["schema_version"] == 1 and summary["swarmbox_version"] == sb.__version__
    assert summary["robots"]["count"] == world.n
    assert ("list" in summary["robots"]) == (world.n <= 1000)
