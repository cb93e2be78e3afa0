// expect: in worlds and swarmbox test: every kind of check both holds and fails on purpose-built
// worlds (a check that cannot fail is a defect), bad checks are refused at their key, and the
// report is the same however many scenarios run at once.
#include <doctest/doctest.h>

#include <regex>

#include "support.hpp"
#include "swarmbox/metric.hpp"
#include "swarmbox/all.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

const bool registered = (register_metric("test_expect_x_mean",
                                         [](const World&, const State& s) {
                                           double sum = 0.0;
                                           for (std::size_t i = 0; i < s.size(); ++i) sum += s.x[i];
                                           return sum / static_cast<double>(s.size());
                                         }),
                         true);

// the checks of `expect` on the shipped world, judged
std::vector<CheckResult> judged(const std::string& file, const std::string& expect,
                                std::vector<Override> sets = {}) {
  sets.push_back({"expect", expect});
  const World w = lab_world(file, sets);
  return check_expectations(w, simulate(w));
}

void holds_then_fails(const std::string& file, const std::string& holds, const std::string& fails,
                      const std::string& message, std::vector<Override> sets = {}) {
  CAPTURE(file);
  CAPTURE(holds);
  const auto good = judged(file, "[" + holds + "]", sets);
  REQUIRE(good.size() == 1);
  CHECK_MESSAGE(good[0].passed, good[0].message);
  CAPTURE(fails);
  const auto bad = judged(file, "[" + fails + "]", sets);
  REQUIRE(bad.size() == 1);
  CHECK_FALSE(bad[0].passed);
  CHECK_MESSAGE(has(bad[0].message, message), bad[0].message);
}

// a shipped world's text without its own expect: block (the tests give their own)
std::string without_expect(const std::string& file) {
  std::istringstream in(read_text(world_path(file)));
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("expect:", 0) != 0) out += line + "\n";
  return out;
}

}  // namespace

TEST_CASE("every kind of check holds where the run shows it and fails where it does not") {
  (void)registered;
  CHECK(judged("single_integrator_point_obstacle.yaml", "[no_collision]")[0].passed);
  CHECK_FALSE(judged("collision_no_repulsion.yaml", "[no_collision]")[0].passed);
  CHECK(has(judged("collision_no_repulsion.yaml", "[no_collision]")[0].message, "between robot 0 and obstacle 0"));
  CHECK(judged("collision_no_repulsion.yaml", "[{no_collision: {between: robots}}]")[0].passed);
  CHECK_FALSE(judged("collision_no_repulsion.yaml", "[{no_collision: {between: obstacles}}]")[0].passed);
  const auto packed = judged("flocking_r1r2_5.yaml", "[{no_collision: {between: robots}}]");  // R2 packs them
  CHECK_FALSE(packed[0].passed);
  CHECK(has(packed[0].message, "robot-robot"));
  holds_then_fails("unicycle_point_obstacle.yaml", "{min_clearance: {at_least: 0.01}}",
                   "{min_clearance: {at_least: 5}}", "closest clearance");
  holds_then_fails("unicycle_point_obstacle.yaml", "{reach_goal: {tolerance: 0.2}}",
                   "{reach_goal: {within: 1, tolerance: 0.2}}", "of its goal only at t = ");
  holds_then_fails("unicycle_point_obstacle.yaml", "{reach_goal: {tolerance: 0.2}}",
                   "{reach_goal: {goal: [-20, 0], tolerance: 0.2}}", "from its goal at t = ");
  holds_then_fails("consensus_graph_path.yaml", "{consensus: {within: 30, tolerance: 0.01}}",
                   "{consensus: {within: 1, tolerance: 0.01}}", "only from t = ");
  holds_then_fails("consensus_graph_path.yaml", "{consensus: {tolerance: 0.01}}", "{consensus: {tolerance: 1e-30}}",
                   "never below 1e-30");
  holds_then_fails("flocking_radius.yaml", "{flock: {aligned: {tolerance: 0.05}}}",
                   "{flock: {aligned: {within: 0.1, tolerance: 0.05}}}", "velocity disagreement");
  CHECK(judged("flocking_radius.yaml", "[{flock: {connected: true}}]")[0].passed);  // ρ = 4.5: one flock
  const auto split = judged("flocking_radius.yaml", "[{flock: {connected: true}}]", {{"network.rho", "1.5"}});
  CHECK_FALSE(split[0].passed);
  CHECK(has(split[0].message, "split into"));
  holds_then_fails("consensus_graph_path.yaml", "{metric: {name: disagreement, final: {at_most: 0.01}}}",
                   "{metric: {name: disagreement, max: {at_most: 0.01}}}", "disagreement max");
  holds_then_fails("consensus_graph_path.yaml", "{metric: {name: test_expect_x_mean, mean: {at_least: 1.4, at_most: 1.6}}}",
                   "{metric: {name: test_expect_x_mean, final: {at_least: 2}}}", "test_expect_x_mean final 1.5",
                   {{"metrics", "[test_expect_x_mean]"}});
}

TEST_CASE("a check that cannot apply to the world is refused at its key") {
  const std::string base =
      "name: e\ntime: {dt: 0.1, duration: 1}\nrobots:\n  - {model: single_integrator, label: pair, position: [[0, 0], "
      "[1, 0]]}\n";
  const auto problem = [&](const std::string& expect) { return world_error_of(base + "expect: " + expect + "\n"); };
  CHECK(has(problem("[{reach_goal: {tolerance: 0.1}}]").problem(), "no goal to reach"));
  CHECK(has(problem("[{flock: {connected: true}}]").problem(), "no network"));
  CHECK(has(problem("[{metric: {name: disagreemnt, final: {at_most: 1}}}]").problem(), "did you mean 'disagreement'"));
  CHECK(has(problem("[{metric: {name: disagreement, final: {at_most: 1, at_least: 2}}}]").problem(), "no value can pass"));
  CHECK(has(problem("[{reach_goal: {goal: [1, 1], tolerance: 0.1, robots: pairs}}]").problem(), "did you mean 'pair'"));
  CHECK(has(problem("[{reach_goal: {goal: [1, 1], tolerance: 0.1, robots: [2]}}]").problem(), "robot 2 does not exist"));
  CHECK(has(problem("[{no_collision: {between: obstacles}}]").problem(), "no obstacles"));
  CHECK(has(problem("[{reach_gaol: {tolerance: 1}}]").problem(), "did you mean 'reach_goal'"));
  const WorldError e = problem("[{consensus: {within: 1}}]");
  CHECK(e.key_path() == "expect[0].consensus.tolerance");
  CHECK(e.line() == 5);
  CHECK(has(problem("{seeds: 1:3}").problem(), "checks"));
  // before: "must be a list of checks (...), got a list"
  CHECK(has(problem("[]").problem(), "is an empty list"));
  CHECK(has(problem("{seeds: 1:3, checks: []}").problem(), "is an empty list"));
  // and swarmbox graph of a world where no robot hears another: not "stable (dt < 0 s)"
  const ScratchFolder dir("graph-of-one");
  write_text(dir.path() / "one.yaml", base + "controller: {type: consensus}\nnetwork: {type: graph, edges: []}\n");
  const Outcome g = swarmbox_cli({"graph", dir / "one.yaml"});
  INFO(g.out << g.err);
  CHECK(g.status == 0);
  CHECK(has(g.out, "stable for any dt (no robot hears another"));
  CHECK_FALSE(has(g.out, "dt < 0 s"));
}

TEST_CASE("swarmbox test: one line per scenario, a failing seed named, the same report at -j 1 and -j 2") {
  const ScratchFolder dir("swarmbox-test");
  write_text(dir.path() / "a_path.yaml", without_expect("consensus_graph_path.yaml") +
                                             "expect: [{consensus: {within: 30, tolerance: 0.01}}]\n");
  // uniform random starts: some seeds put the robots closer than 1.5 m at t = 0
  write_text(dir.path() / "b_random.yaml",
             "name: random starts\ntime: {dt: 0.1, duration: 1}\nphysics: euler\nrobots:\n"
             "  - {model: single_integrator, radius: 0, count: 4, position: {uniform: {min: [0, 0], max: [3, 3]}}}\n"
             "controller: {type: consensus, gain: 0.1}\nnetwork: {type: complete}\n"
             "expect: {seeds: 1:6, checks: [{min_clearance: {at_least: 0.4}}]}\n");
  write_text(dir.path() / "c_plain.yaml", read_text(world_path("consensus_graph_two_pairs.yaml")));
  const Outcome one = swarmbox_cli({"test", dir.path().string(), "-j", "1", "--junit", dir / "one.xml"});
  const Outcome two = swarmbox_cli({"test", dir.path().string(), "-j", "2", "--junit", dir / "two.xml"});
  CHECK(one.status == 1);
  CHECK(has(one.out, "pass  " + (dir / "a_path.yaml")));
  CHECK(has(one.out, "[seed 1]"));
  CHECK(has(one.out, "FAIL  " + (dir / "b_random.yaml") + "[seed"));
  CHECK(has(one.out, "min_clearance ≥ 0.4 m: closest clearance"));
  CHECK(has(one.out, "1 skipped"));
  const std::regex times(R"(\(\d+\.\d\d s\)|time="[0-9.]+")");
  CHECK(std::regex_replace(one.out, times, "") == std::regex_replace(two.out, times, ""));
  CHECK(std::regex_replace(read_text(dir.path() / "one.xml"), times, "") ==
        std::regex_replace(read_text(dir.path() / "two.xml"), times, ""));
  // -k selects; all passing is exit 0; a world that does not load is bad input, nothing run
  const Outcome only = swarmbox_cli({"test", dir.path().string(), "-k", "a_path"});
  CHECK(only.status == 0);
  CHECK(has(only.out, "1 passed, 0 failed, 7 deselected"));  // scenarios: b_random's six seeds and c_plain
  write_text(dir.path() / "d_broken.yaml", "name: broken\ntime: {dt: -1, duration: 1}\n");
  const Outcome bad = swarmbox_cli({"test", dir.path().string()});
  CHECK(bad.status == 2);
  CHECK(has(bad.err, "d_broken.yaml:2"));
  CHECK_FALSE(has(bad.out, "pass"));
}

TEST_CASE("swarmbox test --out keeps what a failing scenario wrote, and only that") {
  const ScratchFolder dir("swarmbox-test-out");
  write_text(dir.path() / "fails.yaml", without_expect("collision_no_repulsion.yaml") + "expect: [no_collision]\n");
  write_text(dir.path() / "holds.yaml",
             without_expect("single_integrator_point_obstacle.yaml") + "expect: [no_collision]\n");
  const Outcome r = swarmbox_cli({"test", dir / "fails.yaml", dir / "holds.yaml", "--out", dir / "report", "-q"});
  CHECK(r.status == 1);
  CHECK_FALSE(has(r.out, "holds.yaml"));  // -q: only the failures
  CHECK(std::filesystem::exists(dir.path() / "report" / "0_fails" / "report.html"));
  CHECK(std::filesystem::exists(dir.path() / "report" / "0_fails" / "trajectories.png"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "report" / "1_holds"));
  CHECK(has(read_text(dir.path() / "report" / "junit.xml"), "<failure message=\"no_collision: "));
  // the report folder is the test report's: a run is not written there
  CHECK(swarmbox_cli({"run", dir / "holds.yaml", "--out", dir / "report", "-q"}).status == 2);
}

// Before: -k matched files only (a seed could not be picked) and counted files as deselected
TEST_CASE("a pass says which of its analyses' failing verdicts no check holds the run to") {
  // before: worlds/robotarium/leader_follower.yaml passed while its own formation analysis said
  // formed: false, and nothing in the report said so
  const ScratchFolder dir("swarmbox-test-own-verdicts");
  std::string world = without_expect("consensus_graph_path.yaml");
  world.replace(world.find("duration: 40"), 12, "duration: 0.5");  // too short to meet
  write_text(dir.path() / "short.yaml", world + "expect: [no_collision]\n");
  const Outcome o = swarmbox_cli({"test", dir / "short.yaml", "--junit", dir / "j.xml"});
  INFO(o.out);
  CHECK(o.status == 0);
  CHECK(has(o.out, "pass  " + (dir / "short.yaml")));
  CHECK(has(o.out, "unchecked: its consensus analysis: no consensus within the run (disagreement "));
  CHECK(has(read_text(dir.path() / "j.xml"), "unchecked: its consensus analysis"));
  // held to it, the same run fails, and nothing is left unchecked
  write_text(dir.path() / "short.yaml", world + "expect: [no_collision, {consensus: {tolerance: 0.01}}]\n");
  const Outcome held = swarmbox_cli({"test", dir / "short.yaml"});
  CHECK(held.status == 1);
  CHECK_FALSE(has(held.out, "unchecked:"));
}

TEST_CASE("swarmbox test -k picks scenarios by their id, seeds included, and counts scenarios") {
  const ScratchFolder dir("swarmbox-test-k");
  write_text(dir.path() / "random.yaml",
             "name: random starts\ntime: {dt: 0.1, duration: 1}\nphysics: euler\nrobots:\n"
             "  - {model: single_integrator, radius: 0, count: 4, position: {uniform: {min: [0, 0], max: [3, 3]}}}\n"
             "controller: {type: consensus, gain: 0.1}\nnetwork: {type: complete}\n"
             "expect: {seeds: 1:4, checks: [{min_clearance: {at_least: 0}}]}\n");
  const Outcome one = swarmbox_cli({"test", dir.path().string(), "-k", "[seed 3]"});
  CHECK(one.status == 0);
  CHECK(has(one.out, "[seed 3]"));
  CHECK_FALSE(has(one.out, "[seed 2]"));
  CHECK(has(one.out, "1 passed, 0 failed, 3 deselected"));
}
