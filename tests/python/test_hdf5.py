"""trajectory.h5 read with h5py: the same numbers as trajectory.csv's, the documented schema, and
load_run giving the same arrays from either file."""
import shutil
import subprocess

import numpy as np
import pytest

import swarmbox as sb
from conftest import world_path

h5py = pytest.importorskip("h5py")


def test_h5py_reads_the_numbers_the_csv_holds(tmp_path, binary):
    out = tmp_path / "run"
    subprocess.run([binary, "run", world_path("unicycle_two_obstacles.yaml"), "--format", "csv,hdf5",
                    "--every", "3", "--no-plots", "-q", "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    csv = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1, ndmin=2)
    with h5py.File(out / "trajectory.h5", "r") as f:
        n = int(f.attrs["robots"])
        rows = csv.reshape(-1, n, 11)
        assert f.attrs["schema"] == "swarmbox-trajectory/2"
        assert f.attrs["swarmbox_version"] == sb.__version__
        assert f.attrs["every"] == 3 and f.attrs["dt"] > 0
        assert list(f["model"].asstr()[:]) == ["unicycle"] * n
        assert np.array_equal(f["step"][:], rows[:, 0, 0].astype(np.int64))
        np.testing.assert_allclose(f["t"][:], rows[:, 0, 1], rtol=1e-11)  # the CSV rounds t to 12 digits
        # every other number bit for bit
        assert np.array_equal(f["position"][:], rows[:, :, 3:5])
        assert np.array_equal(f["heading"][:], rows[:, :, 5])
        assert np.array_equal(f["speed"][:], rows[:, :, 6])
        assert np.array_equal(f["velocity"][:], rows[:, :, 7:9])
        assert np.array_equal(f["control"][:], rows[:, :, 9:11])
        assert f["position"].compression == "gzip" and f["position"].shuffle


def test_an_integrator_swarm_has_no_speed_dataset_and_its_norm_is_the_csv_speed(tmp_path, binary):
    out = tmp_path / "run"
    subprocess.run([binary, "run", world_path("flocking_radius.yaml"), "--set", "time.duration=1",
                    "--format", "csv,hdf5", "--no-plots", "-q", "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    rows = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1, ndmin=2)
    with h5py.File(out / "trajectory.h5", "r") as f:
        assert "speed" not in f
        v = f["velocity"][:]
        rows = rows.reshape(-1, v.shape[1], 11)
        # the speed docs/outputs.md says to compute: the CSV's, bit for bit
        assert np.array_equal(np.sqrt(v[..., 0] ** 2 + v[..., 1] ** 2), rows[:, :, 6])
        assert np.array_equal(f["heading"][:], rows[:, :, 5])


def test_load_run_reads_either_file_to_the_same_arrays(tmp_path):
    world = sb.load_world(world_path("flocking_radius.yaml"), set={"physics": "euler", "time.duration": 2})
    sim = sb.Simulation(world, outputs={"format": ["csv", "hdf5"], "plots": False})
    sim.run()
    sim.write_outputs(str(tmp_path / "both"))
    from_h5 = sb.load_run(tmp_path / "both")
    (tmp_path / "both" / "trajectory.h5").rename(tmp_path / "elsewhere.h5")
    from_csv = sb.load_run(tmp_path / "both")
    for key in ("step", "positions", "velocities", "headings", "speeds", "controls"):
        assert np.array_equal(from_h5[key], from_csv[key]), key
    np.testing.assert_allclose(from_h5["t"], from_csv["t"], rtol=1e-11)
    assert from_h5["positions"].shape == (201, 20, 2)


def test_an_unknown_format_is_refused_with_the_formats_there_are(tmp_path):
    world = sb.load_world(world_path("flocking_radius.yaml"), set={"physics": "euler", "time.duration": 0.1})
    with pytest.raises(ValueError, match="the formats are csv and hdf5"):
        sb.Simulation(world, outputs={"format": "parquet"})


def test_a_file_of_schema_1_is_still_read_as_it_was_written(tmp_path, binary):
    # 0.2.0 wrote speed for every swarm, under schema 1: load_run and compare still read such files
    new = tmp_path / "new"
    subprocess.run([binary, "run", world_path("flocking_radius.yaml"), "--set", "time.duration=1",
                    "--format", "hdf5", "--no-plots", "-q", "--out", str(new)], check=True, stdout=subprocess.DEVNULL)
    old = tmp_path / "old"
    shutil.copytree(new, old)
    with h5py.File(old / "trajectory.h5", "r+") as f:
        v = f["velocity"][:]
        f.create_dataset("speed", data=np.hypot(v[..., 0], v[..., 1]) * (1 + 2 ** -40))  # visibly its own
        f.attrs["schema"] = "swarmbox-trajectory/1"
    from_old, from_new = sb.load_run(old), sb.load_run(new)
    assert not np.array_equal(from_old["speeds"], from_new["speeds"])  # the stored speeds, not recomputed
    np.testing.assert_allclose(from_old["speeds"], from_new["speeds"], rtol=1e-11)
    figures = {}
    for run in (old, new):
        subprocess.run([binary, "compare", str(run), "--labels", "run", "--svg", "--out", str(tmp_path / f"{run.name}-cmp")],
                       check=True, stdout=subprocess.DEVNULL)
        figures[run.name] = (tmp_path / f"{run.name}-cmp" / "compare_velocities.svg").read_text()
    assert figures["old"] == figures["new"]  # speeds within 1e-12 draw the same curves
    with h5py.File(old / "trajectory.h5", "r+") as f:
        f.attrs["schema"] = "swarmbox-trajectory/9"
    result = subprocess.run([binary, "compare", str(old), "--out", str(tmp_path / "refused")], capture_output=True, text=True)
    assert result.returncode == 2 and "swarmbox-trajectory/9" in result.stderr
