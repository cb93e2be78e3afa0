// trajectory.h5: the same numbers as trajectory.csv, bit for bit; the same bytes run after run and
// whatever the number of threads; read back by compare; clear errors for files that are not one.
#include <doctest/doctest.h>

#include <fstream>

#include "support.hpp"
#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/outputs/trajectory_hdf5.hpp"
#include "swarmbox/study/run_folder.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

OutputOptions both_formats(std::int64_t every = 0) {
  OutputOptions o;
  o.plots = false;
  o.csv = o.hdf5 = true;
  o.every = every;
  return o;
}

void write_run(const World& world, const OutputOptions& options, const fs::path& folder) {
  Simulation sim(world, options);
  sim.run();
  sim.write_outputs(folder, options);
}

void check_same_records(const Record& a, const Record& b) {
  REQUIRE(a.samples() == b.samples());
  REQUIRE(a.robots() == b.robots());
  // trajectory.csv writes t to 12 significant digits, trajectory.h5 exactly
  for (std::size_t k = 0; k < a.samples(); ++k) CHECK(a.time[k] == doctest::Approx(b.time[k]).epsilon(1e-11));
  // Record keeps floats: equal floats of equal doubles; the doubles are checked in Python (h5py)
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
  CHECK(a.heading == b.heading);
  CHECK(a.speed == b.speed);
  CHECK(a.vx == b.vx);
  CHECK(a.vy == b.vy);
}

}  // namespace

TEST_CASE("trajectory.h5 reads back as trajectory.csv does, thinned or not, unicycles and double integrators") {
  for (const auto& [file, every] : std::vector<std::pair<std::string, std::int64_t>>{
           {"flocking_radius.yaml", 0}, {"unicycle_two_obstacles.yaml", 7}}) {
    CAPTURE(file);
    const World world = lab_world(file, {parse_override("physics=euler")});
    ScratchFolder scratch("h5-readback");
    write_run(world, both_formats(every), scratch.path() / "run");
    const RunOnDisk csv = read_run_folder(scratch.path() / "run", 300);
    const Record h5 = read_trajectory_hdf5(scratch.path() / "run" / "trajectory.h5", world, 300);
    check_same_records(csv.record, h5);
    // without trajectory.csv, compare reads the HDF5 file
    fs::remove(scratch.path() / "run" / "trajectory.csv");
    check_same_records(read_run_folder(scratch.path() / "run", 300).record, h5);
  }
}

TEST_CASE("a swarm bigger than one chunk's robots, over a step count that is not a whole chunk") {
  const World world = lab_world("flocking_swarm_10000.yaml", {parse_override("physics=euler"),
                                                              parse_override("robots[0].count=9000"),
                                                              parse_override("time.duration=0.05")});
  const auto [per_chunk, steps] = TrajectoryHdf5Writer::chunk_shape(9000);
  CHECK(per_chunk == 4500);  // two equal blocks
  CHECK(steps == 7);         // 6 steps: one chunk, partly filled
  ScratchFolder scratch("h5-swarm");
  write_run(world, both_formats(), scratch.path() / "run");
  check_same_records(read_run_folder(scratch.path() / "run").record,
                     read_trajectory_hdf5(scratch.path() / "run" / "trajectory.h5", world, 2000));
}

// whatever the number of threads: test_threads.cpp
TEST_CASE("trajectory.h5 is the same bytes for the same run") {
  const World world = lab_world("flocking_swarm_1000.yaml", {parse_override("physics=euler"),
                                                             parse_override("time.duration=0.5")});
  ScratchFolder scratch("h5-bytes");
  OutputOptions o = both_formats();
  o.csv = false;
  write_run(world, o, scratch.path() / "a");
  write_run(world, o, scratch.path() / "b");
  const std::string a = read_text(scratch.path() / "a" / "trajectory.h5");
  CHECK(a.size() > 1000);
  CHECK(a == read_text(scratch.path() / "b" / "trajectory.h5"));
  CHECK_FALSE(fs::exists(scratch.path() / "a" / "trajectory.csv"));
}

TEST_CASE("a file that is not a swarmbox trajectory.h5 is refused, naming it") {
  const World world = lab_world("flocking_radius.yaml");
  ScratchFolder scratch("h5-bad");
  std::ofstream(scratch / "text.h5") << "not HDF5\n";
  CHECK_THROWS_WITH_AS(read_trajectory_hdf5(scratch / "text.h5", world, 100),
                       doctest::Contains("text.h5: it is not an HDF5 file"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(read_trajectory_hdf5(scratch / "none.h5", world, 100), doctest::Contains("no such file"),
                       std::invalid_argument);
  // a trajectory of another world: its robots do not match
  const World other = lab_world("consensus_graph_path.yaml", {parse_override("physics=euler")});
  OutputOptions o = both_formats();
  write_run(other, o, scratch.path() / "run");
  CHECK_THROWS_WITH_AS(read_trajectory_hdf5(scratch.path() / "run" / "trajectory.h5", world, 100),
                       doctest::Contains("robots need"), std::invalid_argument);
}

TEST_CASE("--format names the trajectory files, anything else is refused with the formats there are") {
  OutputOptions o;
  set_trajectory_formats(o, "hdf5");
  CHECK((!o.csv && o.hdf5));
  set_trajectory_formats(o, "csv,hdf5");
  CHECK((o.csv && o.hdf5));
  CHECK_THROWS_WITH_AS(set_trajectory_formats(o, "parquet"), doctest::Contains("the formats are csv and hdf5"),
                       std::invalid_argument);
  CHECK_THROWS_AS(set_trajectory_formats(o, ""), std::invalid_argument);
}
