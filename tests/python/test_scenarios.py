"""Scenario tests for CI (issue 22): `swarmbox test`'s JUnit report read back and validated against
the common JUnit schema; world files with expect: collected by the pytest plugin; swarmbox.testing's
assertions."""
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

import swarmbox as sb
from conftest import SOURCE, world_path
from swarmbox import testing

PASSES = open(world_path("unicycle_point_obstacle.yaml")).read()
FAILS = PASSES.replace("expect: [no_collision, {reach_goal: {within: 4}}]",
                       "expect: {seeds: 1:2, checks: [{reach_goal: {within: 1}}]}")


def test_the_junit_report_reads_back_and_validates(binary, tmp_path):
    (tmp_path / "worlds").mkdir()
    (tmp_path / "worlds" / "passes.yaml").write_text(PASSES)
    (tmp_path / "worlds" / "fails.yaml").write_text(FAILS)
    (tmp_path / "worlds" / "plain.yaml").write_text(open(world_path("consensus_graph_two_pairs.yaml")).read())
    report = tmp_path / "report.xml"
    done = subprocess.run([binary, "test", str(tmp_path / "worlds"), "--junit", str(report)], capture_output=True,
                          text=True)
    assert done.returncode == 1, done.stderr
    assert done.stdout.splitlines()[-1] == "1 passed, 2 failed, 1 skipped"
    root = ET.parse(report).getroot()
    assert root.tag == "testsuites" and root.get("tests") == "4" and root.get("failures") == "2"
    # as pytest's JUnit: the class is the file, the name the case's id within it
    cases = {c.get("name"): c for c in root.iter("testcase")}
    assert sorted(cases) == ["fails[seed 1]", "fails[seed 2]", "passes", "plain"]
    failing = cases["fails[seed 2]"]
    assert failing.get("classname") == str(tmp_path / "worlds" / "fails.yaml")
    assert "reach_goal within 1 s: robot 0" in failing.find("failure").get("message")
    assert "reached the goal" in failing.find("system-out").text  # the run's verdicts
    assert cases["plain"].find("skipped") is not None
    if shutil.which("xmllint") is None:
        pytest.skip("no xmllint (Debian's libxml2-utils)")
    valid = subprocess.run(["xmllint", "--noout", "--schema", str(SOURCE / "tests" / "junit.xsd"), str(report)],
                           capture_output=True, text=True)
    assert valid.returncode == 0, valid.stderr


def test_the_pytest_plugin_collects_worlds_with_expectations(tmp_path):
    (tmp_path / "passes.yaml").write_text(PASSES)
    (tmp_path / "fails.yaml").write_text(FAILS)
    (tmp_path / "plain.yaml").write_text(open(world_path("consensus_graph_two_pairs.yaml")).read())
    done = subprocess.run([sys.executable, "-m", "pytest", "-p", "swarmbox.pytest_plugin", "-p", "no:cacheprovider",
                           "-q", str(tmp_path), "--swarmbox-set", "physics=euler"],
                          capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 1, done.stdout + done.stderr
    assert "2 failed, 1 passed" in done.stdout
    assert "fails.yaml[seed 1]:" in done.stdout and "reach_goal within 1 s: robot 0" in done.stdout


def test_the_testing_assertions_say_what_failed():
    summary = sb.Simulation(sb.load_world(world_path("unicycle_point_obstacle.yaml"))).run()
    testing.assert_no_collision(summary)
    testing.assert_reaches(summary, within=4.0)
    testing.assert_expectations(summary)
    with pytest.raises(AssertionError, match="after 1"):
        testing.assert_reaches(summary, within=1.0)
    crash = sb.Simulation(sb.load_world(world_path("collision_no_repulsion.yaml"))).run()
    with pytest.raises(AssertionError, match="contact episodes"):
        testing.assert_no_collision(crash)


def test_the_example_ci_project_passes_its_scenarios_and_fails_the_failing_one(binary):
    ci = SOURCE / "examples" / "ci"
    good = subprocess.run([binary, "test", str(ci / "scenarios"), "-q"], capture_output=True, text=True)
    assert good.returncode == 0, good.stdout + good.stderr
    assert good.stdout.splitlines()[-1] == "12 passed, 0 failed"
    bad = subprocess.run([binary, "test", str(ci / "failing")], capture_output=True, text=True)
    assert bad.returncode == 1 and "reach_goal within 1 s" in bad.stdout
    for workflow in (ci / ".gitlab-ci.yml", ci / ".github" / "workflows" / "scenarios.yml"):
        text = workflow.read_text()
        assert "swarmbox test scenarios/ --junit report.xml --out failures" in text


def test_swarmbox_test_runs_python_laws_on_several_workers(binary, tmp_path):
    # the main thread waits without the GIL: each worker's Python law takes it in turn
    world = (SOURCE / "examples" / "python" / "consensus_path.yaml").read_text()
    for k in range(3):
        (tmp_path / f"law_{k}.yaml").write_text(world + "expect: {seeds: 1:2, checks: [{consensus: {within: 30, "
                                                        "tolerance: 0.001}}]}\n")
    done = subprocess.run([binary, "test", str(tmp_path), "-j", "2", "--plugin",
                           str(SOURCE / "examples" / "python" / "consensus.py")], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.splitlines()[-1] == "6 passed, 0 failed"


def test_sweep_runs_python_laws_on_several_threads_to_the_serial_bytes(binary, tmp_path):
    # -j 2 with a Python law: the threads take the GIL in turn; the files are the serial study's
    world = SOURCE / "examples" / "python" / "consensus_path.yaml"
    law = str(SOURCE / "examples" / "python" / "consensus.py")
    outs = {}
    for jobs in ("1", "2"):
        out = tmp_path / f"j{jobs}"
        done = subprocess.run([binary, "sweep", str(world), "--plugin", law, "--vary", "controller.gain=0.5,1,2,4",
                               "-j", jobs, "-q",
                               "--set", "time.duration=2", "--out", str(out)], capture_output=True, text=True,
                              timeout=120)
        assert done.returncode == 0, done.stdout + done.stderr
        outs[jobs] = {p.relative_to(out): p.read_bytes() for p in sorted(out.rglob("*"))
                      if p.is_file() and p.name != "sweep_timing.csv"}
    assert len(outs["1"]) > 4 and outs["1"] == outs["2"]
