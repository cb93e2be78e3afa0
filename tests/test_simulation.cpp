// The Simulation object, driven by hand: the same run as swarmbox run, step by step, with the
// world's controller or the caller's, the same output bytes, and clear errors when misused.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "support.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/all.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

bool same_state(const State& a, const State& b) {
  if (a.size() != b.size() || a.step != b.step || a.time != b.time) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.x[i] != b.x[i] || a.y[i] != b.y[i] || a.vx[i] != b.vx[i] || a.vy[i] != b.vy[i] ||
        a.heading[i] != b.heading[i] || a.speed[i] != b.speed[i])
      return false;
  return true;
}

const std::string kNoController = R"(name: driven by hand
time: {dt: 0.1, duration: 1}
physics: euler
robots:
  - {model: single_integrator, count: 3, position: {uniform: {min: [0, 0], max: [5, 5]}}}
)";

}  // namespace

TEST_CASE("stepping a Simulation by hand is the run simulate() makes, in K + 1 steps") {
  for (const char* file : {"unicycle_point_obstacle.yaml", "flocking_radius.yaml", "consensus_graph_cycle.yaml"}) {
    CAPTURE(file);
    const World world = lab_world(file, {{"time.duration", "2"}});
    const RunResult whole = simulate(world);
    Simulation sim(world);
    std::int64_t calls = 0;
    while (!sim.done()) {
      sim.step();
      ++calls;
    }
    CHECK(calls == world.time.steps + 1);
    CHECK(sim.state().step == world.time.steps);
    CHECK(sim.state().time == doctest::Approx(2.0));
    CHECK(same_state(sim.state(), whole.final));
    CHECK(sim.result().collisions.episodes == whole.collisions.episodes);
    CHECK(sim.summary().dump() == summary_json(world, whole).dump());
    CHECK_THROWS_AS(sim.step(), std::logic_error);  // the run is over
  }
}

TEST_CASE("step(u) with the built-in law's own controls is the built-in run, in both backends") {
  for (const char* physics : {"euler", "box2d"}) {
    CAPTURE(physics);
    const World world = lab_world("unicycle_two_obstacles.yaml", {{"physics", physics}, {"time.duration", "3"}});
    Simulation builtin(world), driven(world);
    while (!builtin.done()) {
      builtin.step();
      driven.step(driven.controls());
    }
    CHECK(driven.done());
    CHECK(same_state(builtin.state(), driven.state()));
    // the same run, said honestly: the caller's controls drove it, and the world's law did not
    Json said = driven.summary(), expected = builtin.summary();
    CHECK(said["controller"] == "caller's controls");
    CHECK(said["world_controller"]["used"] == false);
    CHECK(said["world_controller"]["params"] == expected["controller_params"]);
    for (const char* key : {"controller", "controller_params", "world_controller"}) said.erase(key), expected.erase(key);
    CHECK(expected.dump() == said.dump());
  }
}

TEST_CASE("write_outputs writes the bytes swarmbox run writes") {
  ScratchFolder dir("sim-outputs");
  const std::string file = world_path("consensus_graph_path.yaml");
  REQUIRE(swarmbox_cli({"run", file, "--out", dir / "cli", "-q", "--every", "7", "--size", "640x360"}).status ==
          cli::kOk);
  OutputOptions o;
  o.every = 7;
  o.width = 640;
  o.height = 360;
  Simulation sim(load_world(file), o);
  while (!sim.done()) sim.step();
  const OutputsWritten written = sim.write_outputs(dir.path() / "api");
  CHECK(written.every == 7);
  CHECK(written.pictures.figures.size() >= 4);
  const std::vector<std::string> files = listing(dir.path() / "cli");
  CHECK(listing(dir.path() / "api") == files);
  for (const std::string& f : files) {
    CAPTURE(f);
    CHECK(read_text(dir.path() / "cli" / f) == read_text(dir.path() / "api" / f));
  }
}

TEST_CASE("outputs written mid-run stay as written while the run goes on, and each folder has its own file") {
  // trajectory.csv is the run's spool given a name where it can be (no copy): the run's next rows
  // must not reach a file already written, nor a second folder share the first one's file
  ScratchFolder dir("sim-outputs-midway");
  OutputOptions o;
  o.plots = false;
  Simulation sim(load_world(world_path("consensus_graph_path.yaml")), o);
  for (int k = 0; k < 50; ++k) sim.step();
  sim.write_outputs(dir.path() / "a");
  const std::string a = read_text(dir.path() / "a" / "trajectory.csv");
  sim.write_outputs(dir.path() / "b");
  CHECK(read_text(dir.path() / "b" / "trajectory.csv") == a);
  for (int k = 0; k < 50; ++k) sim.step();
  sim.write_outputs(dir.path() / "c");
  const std::string c = read_text(dir.path() / "c" / "trajectory.csv");
  CHECK(read_text(dir.path() / "a" / "trajectory.csv") == a);  // untouched by the 50 steps after it
  CHECK(read_text(dir.path() / "b" / "trajectory.csv") == a);
  CHECK(c.size() > a.size());
  CHECK(c.compare(0, a.size(), a) == 0);  // the same rows, then the new ones
  struct stat sa, sb, sc;
  REQUIRE(::stat((dir.path() / "a" / "trajectory.csv").c_str(), &sa) == 0);
  REQUIRE(::stat((dir.path() / "b" / "trajectory.csv").c_str(), &sb) == 0);
  REQUIRE(::stat((dir.path() / "c" / "trajectory.csv").c_str(), &sc) == 0);
  CHECK(sa.st_ino != sb.st_ino);
  CHECK(sa.st_ino != sc.st_ino);
  CHECK(sa.st_nlink == 1);
  // and the whole run's, from a run of its own, is the same file
  while (!sim.done()) sim.step();
  sim.write_outputs(dir.path() / "d");
  REQUIRE(swarmbox_cli({"run", world_path("consensus_graph_path.yaml"), "--out", dir / "cli", "-q", "--no-plots"}).status ==
          cli::kOk);
  CHECK(read_text(dir.path() / "d" / "trajectory.csv") == read_text(dir.path() / "cli" / "trajectory.csv"));
}

TEST_CASE("write_outputs refuses what was not recorded and says how to record it") {
  ScratchFolder dir("sim-unrecorded");
  const World world = lab_world("single_integrator_point_obstacle.yaml", {{"time.duration", "1"}});
  Simulation plain(world);
  plain.run();
  CHECK_THROWS_WITH_AS(plain.write_outputs(dir.path()), doctest::Contains("OutputOptions"), std::logic_error);

  Simulation recorded(world, OutputOptions{});
  recorded.run();
  OutputOptions video;
  video.video = true;
  CHECK_THROWS_WITH_AS(recorded.write_outputs(dir.path(), video), doctest::Contains("frames"), std::invalid_argument);
  OutputOptions every;
  every.every = 3;
  CHECK_THROWS_AS(recorded.write_outputs(dir.path(), every), std::invalid_argument);
  OutputOptions fewer;
  fewer.plots = false;  // fewer pictures than recorded is fine
  recorded.write_outputs(dir.path(), fewer);
  CHECK(listing(dir.path()) == std::vector<std::string>{".swarmbox-folder", "report.html", "robots.csv", "summary.json", "trajectory.csv", "world.yaml"});

  Simulation late(world);
  late.step();
  CHECK_THROWS_AS(late.record_outputs(OutputOptions{}), std::logic_error);  // only before the first step
}

TEST_CASE("a NaN in the caller's controls stops the run naming the step and robot") {
  ScratchFolder dir("sim-nan");
  Simulation sim(world_from_yaml(kNoController), OutputOptions{});
  Controls u(sim.size());
  for (int k = 0; k < 3; ++k) sim.step(u);
  u.ux[1] = std::nan("");
  try {
    sim.step(u);
    FAIL("expected a blow-up");
  } catch (const NumericalBlowUp& e) {
    CHECK(e.step == 3);
    CHECK(e.robot == 1);
    CHECK(std::string(e.what()).find("robot 1") != std::string::npos);
  }
  CHECK_THROWS_AS(sim.step(Controls(sim.size())), std::logic_error);
  CHECK_THROWS_AS(sim.write_outputs(dir.path()), std::logic_error);
  CHECK(listing(dir.path()).empty());
}

TEST_CASE("a state that overflows names its first robot by id, whichever worker finds one first") {
  // 3,000 robots: the check is split over the workers; robots in both halves overflow in one step
  const std::string yaml = R"(name: overflow
time: {dt: 0.1, duration: 1000}
physics: euler
robots:
  - {model: single_integrator, count: 3000, position: {uniform: {min: [0, 0], max: [50, 50]}}}
)";
  for (const std::vector<std::size_t>& bad : {std::vector<std::size_t>{2900, 1600}, {2900, 1600, 700}}) {
    Simulation sim(world_from_yaml(yaml));
    Controls u(sim.size());
    for (std::size_t i : bad) u.ux[i] = 9e149;  // x grows by 9e148 a step: past 1e150, where squares overflow, in step 12
    std::int64_t steps = 0;
    try {
      for (; steps < 100; ++steps) sim.step(u);
      FAIL("expected a blow-up");
    } catch (const NumericalBlowUp& e) {
      CHECK(e.step > 1);
      CHECK(e.robot == *std::min_element(bad.begin(), bad.end()));
    }
  }
}

// Before (issue 50): a state of 1e300 is finite, so it ran on: speeds, distances and disagreement
// came out infinite, written with exit 0 (sensing noise 1e300, or a law returning 1e300).
TEST_CASE("a state whose square overflows is a blow-up, as NaN is") {
  Simulation sim(world_from_yaml(kNoController));
  Controls u(sim.size());
  u.uy[2] = 1e300;
  try {
    sim.step(u);
    FAIL("expected a blow-up");
  } catch (const NumericalBlowUp& e) {
    CHECK(e.robot == 2);
    CHECK(has(e.what(), "beyond 1e150"));
  }
  ScratchFolder dir("sim-huge-noise");
  const Outcome o = swarmbox_cli({"run", world_path("consensus_graph_path.yaml"), "--set",
                                  "sensing={position_noise: 1e300}", "--out", dir / "o", "-q"});
  CHECK(o.status == cli::kBlowUp);
  CHECK(has(o.err, "numerical blow-up at step"));
  CHECK_FALSE(fs::exists(dir.path() / "o"));
}

TEST_CASE("a world without a controller is stepped with the caller's controls") {
  Simulation sim(world_from_yaml(kNoController));
  CHECK(std::holds_alternative<NoController>(sim.world().controller));
  CHECK_THROWS_WITH_AS(sim.step(), doctest::Contains("step(u)"), std::logic_error);
  CHECK_THROWS_AS(sim.step(Controls(2)), std::invalid_argument);  // three robots
  Controls u(sim.size());
  for (std::size_t i = 0; i < sim.size(); ++i) u.set(i, {1.0, -0.5});
  const State s0 = sim.state();
  while (!sim.done()) sim.step(u);
  // p(K) = p(0) + K dt u
  for (std::size_t i = 0; i < sim.size(); ++i) {
    CHECK(sim.state().x[i] == doctest::Approx(s0.x[i] + 1.0));
    CHECK(sim.state().y[i] == doctest::Approx(s0.y[i] - 0.5));
  }
  CHECK(sim.summary()["controller"] == "caller's controls");
  CHECK_FALSE(sim.summary().contains("world_controller"));  // there was no law of the world's to use
  // swarmbox run has nobody to ask for controls
  ScratchFolder dir("sim-none");
  write_text(dir.path() / "none.yaml", kNoController);
  const Outcome o = swarmbox_cli({"run", dir / "none.yaml", "--out", dir / "out", "-q"});
  CHECK(o.status == cli::kBadInput);
  CHECK(o.err.find("no controller") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path() / "out"));
}

TEST_CASE("the summary so far follows the run as it goes") {
  const World world = lab_world("collision_no_repulsion.yaml");
  Simulation sim(world);
  CHECK(sim.collisions().episodes == 0);
  // the robot touches the obstacle at t = 0.6 s (step 60)
  while (sim.state().step < 50) sim.step();
  CHECK(sim.collisions().episodes == 0);
  CHECK(sim.summary()["steps"] == world.time.steps);
  while (sim.state().step < 80) sim.step();
  CHECK(sim.collisions().episodes >= 1);
  CHECK(sim.summary()["collisions"]["first_time"].get<double>() == doctest::Approx(0.6));
  CHECK(sim.result().final.step == 80);
}

TEST_CASE("neighbors returns sorted rows of exactly the pairs strictly closer than rho") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  State s(600);
  for (std::size_t i = 0; i < s.size(); ++i) s.x[i] = u(rng), s.y[i] = u(rng);
  // a pair exactly ρ apart is not a neighbour pair
  s.x[0] = 1.0, s.y[0] = 1.0, s.x[1] = 2.5, s.y[1] = 1.0;
  const double rho = 1.5;
  const Neighbors nb = neighbors(s, rho);
  REQUIRE(nb.size() == s.size());
  std::size_t edges = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::vector<std::uint32_t> expected;
    for (std::size_t j = 0; j < s.size(); ++j)
      if (j != i && norm(s.position(i) - s.position(j)) < rho) expected.push_back(static_cast<std::uint32_t>(j));
    const std::vector<std::uint32_t> row(nb.index.begin() + nb.begin[i], nb.index.begin() + nb.begin[i + 1]);
    CHECK(row == expected);
    edges += row.size();
  }
  CHECK(edges > s.size());  // the test is not vacuous
  const std::vector<std::uint32_t> row0(nb.index.begin() + nb.begin[0], nb.index.begin() + nb.begin[1]);
  CHECK(std::find(row0.begin(), row0.end(), 1u) == row0.end());
  CHECK_THROWS_AS(neighbors(s, 0.0), std::invalid_argument);
}
