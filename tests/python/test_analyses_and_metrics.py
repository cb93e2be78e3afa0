"""Analyses follow the question, not the law (issue 19, parts 3 and 4): a Python consensus law gets
the built-in law's consensus analysis, with the Laplacian protocol's prediction "for comparison";
a registered metric reaches metrics.csv, summary.json, report.html, sweep.csv, sweep_stats.csv and
sweep.png, each checked against the metric recomputed from trajectory.csv."""
import csv
import json
import subprocess

import numpy as np
import pytest

import consensus  # noqa: F401  (registers laplacian_consensus)
import swarmbox as sb
from conftest import SOURCE, world_path

EXAMPLES = SOURCE / "examples" / "python"


def columns(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [r[k] for r in rows] for k in rows[0]}


def test_a_python_consensus_law_gets_the_builtin_analysis_to_1e_12(binary, tmp_path):
    overrides = {"time.duration": 20}
    mine = sb.Simulation(sb.load_world(str(EXAMPLES / "consensus_path.yaml"), set=overrides)).run(
        out=str(tmp_path / "mine"))
    builtin = sb.Simulation(sb.load_world(world_path("consensus_graph_path.yaml"),
                                          set={**overrides, "physics": "euler"})).run(out=str(tmp_path / "builtin"))
    assert mine["controller"] == "laplacian_consensus" and builtin["controller"] == "consensus"
    a, b = columns(tmp_path / "mine" / "metrics.csv"), columns(tmp_path / "builtin" / "metrics.csv")
    assert a["t"] == b["t"]
    assert np.max(np.abs(np.array(a["disagreement"], float) - np.array(b["disagreement"], float))) < 1e-12
    rate_mine, rate_builtin = mine["consensus"]["measured"]["rate"], builtin["consensus"]["measured"]["rate"]
    assert abs(rate_mine - rate_builtin) < 1e-12
    # the predicted rate is the Laplacian protocol's, shown for comparison; the built-in law's is its own
    predicted = mine["consensus"]["predicted"]
    assert "Laplacian protocol" in predicted["for_comparison"] and "for comparison" in predicted["for_comparison"]
    assert predicted["rate_discrete"] == builtin["consensus"]["predicted"]["rate_discrete"]
    assert "for_comparison" not in builtin["consensus"]["predicted"]
    report = (tmp_path / "mine" / "report.html").read_text()
    assert "laplacian_consensus" in report and "for comparison" in report
    assert (tmp_path / "mine" / "disagreement.png").stat().st_size > 1000
    # the lab report's tables mark the prediction too (before: a bare "predicted rate" cell)
    subprocess.run([binary, "report", tmp_path / "mine", "--plugin", EXAMPLES / "consensus.py", "--out",
                    tmp_path / "lab.html", "-q"], check=True)
    lab = (tmp_path / "lab.html").read_text()
    assert f"{predicted['rate_discrete']:.4g} (for comparison)" in lab
    assert "predicted (predicted by the Laplacian protocol" in lab


LAWS = '''import numpy as np
import swarmbox as sb

ANGLES = 2 * np.pi * np.arange(6) / 6
CORNERS = np.stack([np.cos(ANGLES), np.sin(ANGLES)], axis=1)  # a unit hexagon around the centroid


def hexagon(p):
    k = p.number("k", 1.0)
    return lambda sim: -k * (sim.positions - (sim.positions.mean(axis=0) + CORNERS))


def hexagon_error(sim):
    """The largest distance of a robot from its corner of the hexagon."""
    p = sim.positions
    return float(np.max(np.linalg.norm(p - (p.mean(axis=0) + CORNERS), axis=1)))


sb.register_controller("hexagon", hexagon)
sb.register_metric("hexagon_error", hexagon_error)
'''

WORLD = """name: six robots make a hexagon
seed: 4
time: {dt: 0.05, duration: 3}
physics: euler
robots:
  - model: single_integrator
    radius: 0
    count: 6
    position: {uniform: {min: [-3, -3], max: [3, 3]}}
controller: {type: hexagon, k: 1}
metrics: [hexagon_error]
"""

CORNERS = np.stack([np.cos(2 * np.pi * np.arange(6) / 6), np.sin(2 * np.pi * np.arange(6) / 6)], axis=1)


def hexagon_errors(run_folder):
    """The metric recomputed from trajectory.csv: (t, value) at every step it holds."""
    data = np.loadtxt(run_folder / "trajectory.csv", delimiter=",", skiprows=1).reshape(-1, 6, 11)
    p = data[:, :, 3:5]
    errors = np.max(np.linalg.norm(p - (p.mean(axis=1, keepdims=True) + CORNERS), axis=2), axis=1)
    return data[:, 0, 1], errors


def program(binary, *args):
    done = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done


def test_a_registered_metric_reaches_every_output_of_a_run_and_a_sweep(binary, tmp_path):
    (tmp_path / "laws.py").write_text(LAWS)
    (tmp_path / "hexagon.yaml").write_text(WORLD)
    run = tmp_path / "run"
    program(binary, "run", tmp_path / "hexagon.yaml", "--plugin", tmp_path / "laws.py", "--out", run, "-q")
    t, expected = hexagon_errors(run)
    metrics = columns(run / "metrics.csv")
    assert list(metrics) == ["t", "hexagon_error"]
    np.testing.assert_allclose(np.array(metrics["t"], float), t, rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.array(metrics["hexagon_error"], float), expected, rtol=0, atol=1e-12)
    block = json.loads((run / "summary.json").read_text())["metrics"]["hexagon_error"]
    assert block["source"] == "world" and block["steps"] == len(t)
    assert abs(block["final"] - expected[-1]) < 1e-12 and abs(block["max"] - expected.max()) < 1e-12
    assert abs(block["min"] - expected.min()) < 1e-12 and abs(block["mean"] - expected.mean()) < 1e-12
    assert block["time_of_min"] == pytest.approx(t[np.argmin(expected)]) and block["time_of_max"] == 0
    assert "hexagon_error" in (run / "report.html").read_text()
    assert (run / "metrics.png").stat().st_size > 1000

    study = tmp_path / "study"
    program(binary, "sweep", tmp_path / "hexagon.yaml", "--plugin", tmp_path / "laws.py", "--vary",
            "controller.k=0.5,2", "--out", study, "-q")
    rows = columns(study / "sweep.csv")
    for i, folder in enumerate(sorted(p for p in study.iterdir() if p.is_dir())):
        _, errors = hexagon_errors(folder)
        for stat, value in (("final", errors[-1]), ("mean", errors.mean()), ("min", errors.min()),
                            ("max", errors.max())):
            assert abs(float(rows[f"hexagon_error_{stat}"][i]) - value) < 1e-12
    # a faster law ends nearer its hexagon
    assert float(rows["hexagon_error_final"][1]) < float(rows["hexagon_error_final"][0])
    stats = (study / "sweep_stats.csv").read_text()
    assert "hexagon_error_final" in stats and "hexagon_error_mean" in stats
    assert (study / "sweep.png").stat().st_size > 1000
    assert "hexagon_error" in (study / "report.html").read_text()
    # compare: a panel of its own, a line per run
    folders = sorted(p for p in study.iterdir() if p.is_dir())
    program(binary, "compare", *folders, "--plugin", tmp_path / "laws.py", "--out", tmp_path / "cmp")
    assert (tmp_path / "cmp" / "compare_metrics.png").stat().st_size > 1000
    runs = json.loads((tmp_path / "cmp" / "summary.json").read_text())["comparison"]["runs"]
    assert [r["metrics"]["hexagon_error"]["final"] for r in runs] == [
        float(v) for v in rows["hexagon_error_final"]]


def test_a_laws_own_metrics_and_a_python_metric_reach_the_run_from_python(tmp_path):
    class Rendezvous:
        def compute(self, sim):
            return sim.positions.mean(axis=0) - sim.positions

        def metrics(self, sim):
            return {"spread": float(np.ptp(sim.positions[:, 0]))}

    sb.register_controller("rendezvous_with_metrics", lambda p: Rendezvous(), replace=True)
    sb.register_metric("centroid_x", lambda sim: float(sim.positions[:, 0].mean()), replace=True)
    world = sb.world_from_yaml(WORLD.replace("type: hexagon, k: 1", "type: rendezvous_with_metrics")
                               .replace("[hexagon_error]", "[centroid_x]"))
    sim = sb.Simulation(world, record=True)
    summary = sim.run()
    assert summary["metrics"]["centroid_x"]["source"] == "world"
    assert summary["metrics"]["spread"]["source"] == "controller"
    history = sim.history()
    x = history["positions"][:, :, 0]
    np.testing.assert_allclose(history["metrics"]["centroid_x"], x.mean(axis=1), atol=1e-12)
    np.testing.assert_allclose(history["metrics"]["spread"], np.ptp(x, axis=1), atol=1e-12)
    assert "centroid_x" in sb.registered_metrics()
    with pytest.raises(ValueError, match="registered already"):
        sb.register_metric("centroid_x", lambda sim: 0.0)
    sb.register_metric("broken", lambda sim: "a lot", replace=True)
    with pytest.raises(RuntimeError, match="metric 'broken' at step 0 .* not a number"):
        sb.Simulation(sb.world_from_yaml(WORLD.replace("[hexagon_error]", "[broken]")
                                         .replace("type: hexagon, k: 1", "type: rendezvous_with_metrics"))).run()
    assert sb.unregister_metric("broken") and not sb.unregister_metric("broken")


def test_a_laws_declared_metrics_are_sweep_columns(tmp_path):
    # before: docs/python.md promised NAME_final/_mean/_min/_max for a law's own metrics, and a
    # sweep had no such column: its columns are fixed before the first run, and nothing named them
    class Rendezvous:
        metric_names = ["spread"]

        def __init__(self, gain):
            self.gain = gain

        def compute(self, sim):
            return self.gain * (sim.positions.mean(axis=0) - sim.positions)

        def metrics(self, sim):
            return {"spread": float(np.ptp(sim.positions[:, 0]))}

    sb.register_controller("declared_rendezvous", lambda p: Rendezvous(p.number("gain", 1.0)), replace=True)
    world = tmp_path / "w.yaml"
    world.write_text(WORLD.replace("type: hexagon, k: 1", "type: declared_rendezvous, gain: 1")
                     .replace("metrics: [hexagon_error]\n", ""))
    rows = sb.sweep(str(world), vary={"controller.gain": [0.5, 2]}, out=str(tmp_path / "st"))
    assert all(r["error"] is None for r in rows), rows
    for r in rows:
        assert {"spread_final", "spread_mean", "spread_min", "spread_max"} <= set(r)
        assert r["spread_min"] <= r["spread_final"] <= r["spread_max"]
    # a stronger pull ends closer together; and the run's own summary says the same final value
    assert rows[1]["spread_final"] < rows[0]["spread_final"]
    summary = json.loads((tmp_path / "st" / rows[0]["folder"] / "summary.json").read_text())
    assert summary["metrics"]["spread"]["final"] == rows[0]["spread_final"]
    with open(tmp_path / "st" / "sweep_stats.csv") as f:
        assert "spread_final_mean" in next(csv.reader(f))

    # a law that reports other names than it declared is stopped at once, naming both
    class Liar(Rendezvous):
        metric_names = ["radius"]

    sb.register_controller("declared_liar", lambda p: Liar(1.0), replace=True)
    liar = sb.world_from_yaml(WORLD.replace("type: hexagon, k: 1", "type: declared_liar")
                              .replace("metrics: [hexagon_error]\n", ""))
    with pytest.raises(RuntimeError, match="declared the metrics radius .metric_names. but reported spread"):
        sb.Simulation(liar).run()
    # and metric_names must be a list of names
    class Bad(Rendezvous):
        metric_names = "spread"

    sb.register_controller("declared_badly", lambda p: Bad(1.0), replace=True)
    with pytest.raises(ValueError, match="metric_names is str: give a list"):
        sb.world_from_yaml(WORLD.replace("type: hexagon, k: 1", "type: declared_badly"))


def test_sb_sweep_and_sb_compare_do_what_the_commands_do(binary, tmp_path):
    import filecmp
    world = world_path("consensus_graph_path.yaml")
    overrides = {"physics": "euler", "time.duration": 3}
    rows = sb.sweep(world, vary={"controller.gain": [0.5, 2]}, set=overrides, out=str(tmp_path / "py"))
    assert [r["controller.gain"] for r in rows] == ["0.5", "2"] and [r["run"] for r in rows] == [0, 1]
    assert all(r["error"] is None and r["converged"] in (True, False) for r in rows)
    assert rows[1]["measured_rate"] > 3 * rows[0]["measured_rate"]  # the rate is k·λ₂
    program(binary, "sweep", world, "--set", "physics=euler", "--set", "time.duration=3", "--vary",
            "controller.gain=0.5,2", "--out", tmp_path / "cli", "-q")
    for name in ("sweep.csv", "sweep_stats.csv", "summary.json", "study.json"):
        assert filecmp.cmp(tmp_path / "py" / name, tmp_path / "cli" / name, shallow=False), name
    # rows only, nothing written
    assert sb.sweep(world, vary={"controller.gain": [1]}, seeds=[1, 2], set=overrides)[1]["seed"] == 2
    summary = sb.compare([tmp_path / "py" / rows[0]["folder"], tmp_path / "py" / rows[1]["folder"]],
                         out=str(tmp_path / "cmp"), labels=["slow", "fast"])
    assert [r["label"] for r in summary["comparison"]["runs"]] == ["slow", "fast"]
    assert (tmp_path / "cmp" / "compare_disagreement.png").exists()
    with pytest.raises(ValueError, match="holds one of this command.s inputs"):
        sb.compare([tmp_path / "py" / rows[0]["folder"]], out=str(tmp_path / "py"))
