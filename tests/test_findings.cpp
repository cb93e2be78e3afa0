// One author for each verdict (issue 43): every analysis states its outcome, what fell short and
// what it assumed once (RunResult::findings); `swarmbox run`'s lines, summary.json and `swarmbox
// test`'s unchecked lines are those words, never composed again from the outcome's fields.
#include <doctest/doctest.h>

#include <string>

#include "support.hpp"
#include "render/figure_layout.hpp"
#include "swarmbox/all.hpp"
#include "swarmbox/analysis/expectations.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/world_files/world_error.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

const Finding* finding(const RunResult& r, const std::string& analysis) {
  for (const Finding& f : r.findings)
    if (f.analysis == analysis) return &f;
  return nullptr;
}

// The verdict lines are the findings' statements and assumptions, in order, between the collision
// line (first) and the barrier's (last, when there is one).
void check_lines_are_findings(const World& world, const RunResult& r) {
  std::vector<std::string> expected;
  for (const Finding& f : r.findings) {
    expected.insert(expected.end(), f.statements.begin(), f.statements.end());
    for (const std::string& a : f.assumptions) expected.push_back(f.analysis + " analysis: " + a);
  }
  const std::vector<std::string> lines = run_verdicts(world, r);
  REQUIRE(lines.size() >= expected.size() + 1);
  CHECK(std::equal(expected.begin(), expected.end(), lines.begin() + 1));
  const Json s = summary_json(world, r);
  REQUIRE(s["findings"].size() == r.findings.size());
  for (std::size_t k = 0; k < r.findings.size(); ++k) {
    CHECK(s["findings"][k]["analysis"] == r.findings[k].analysis);
    CHECK(s["findings"][k]["outcome"] == r.findings[k].outcome);
    CHECK(s["findings"][k]["achieved"] == r.findings[k].achieved);
    CHECK(s["findings"][k]["statements"] == r.findings[k].statements);
  }
}

// A user's formation law: it reads target distances (a single one here) and, for the test, holds
// the robots where they are.
struct HoldFormation : Controller {
  explicit HoldFormation(const ControllerParams& p) { (void)p.number("distances"); }
  void compute(const World&, const State&, Controls& u) override { u = Controls(u.size()); }
};
const bool registered = (register_controller<HoldFormation>("test_hold_formation"), true);

// four robots on a square of side √2 around the origin, its sides the network's links
std::string square(const std::string& rest) {
  return "name: square\ntime: {dt: 0.02, duration: 2}\nphysics: euler\nrobots:\n  - model: single_integrator\n"
         "    radius: 0\n    position: [[1, 0], [0, 1], [-1, 0], [0, -1]]\n"
         "network: {type: graph, edges: [[0, 1], [1, 2], [2, 3], [3, 0]]}\n" + rest;
}

}  // namespace

// Before: a formation world driven by a user's law got a consensus verdict and a predicted meeting
// point; a world could not ask for the formation analysis at all.
TEST_CASE("a formation world gets the formation analysis: asked for by analysis:, or by a law that reads distances") {
  REQUIRE(registered);
  // a user's law with a distances key: the formation analysis, not a meeting point
  const World by_law = world_from_yaml(square("controller: {type: test_hold_formation, distances: 1.4142135623730951}\n"),
                                       "square.yaml");
  Simulation sim(by_law);
  CHECK(sim.analyses().formation);
  CHECK_FALSE(sim.analyses().consensus);
  sim.run();
  RunResult r = sim.result();
  const Finding* f = finding(r, "formation");
  REQUIRE(f);
  CHECK(f->outcome == "formed");
  REQUIRE(f->assumptions.size() == 1);
  CHECK(has(f->assumptions[0], "attached by default: the 'test_hold_formation' law reads target distances"));
  CHECK_FALSE(finding(r, "consensus"));
  check_lines_are_findings(by_law, r);

  // the caller's controls, with the distances in the world's analysis: (one per pair, or a matrix)
  const World asked = world_from_yaml(square("analysis: [{formation: {distances: 1, tolerance: 0.05}}]\n"), "asked.yaml");
  Simulation driven(asked);
  driven.drive_with("caller's controls");
  while (!driven.done()) driven.step(Controls(driven.size()));
  r = driven.result();
  f = finding(r, "formation");
  REQUIRE(f);
  CHECK(f->outcome == "not_formed");
  CHECK(has(f->statements.at(0), "a listed pair is 0.414214 m off its distance"));
  CHECK(has(f->assumptions.at(0), "requested by the world's analysis: it holds this run's pairs to the distances given there"));
  CHECK_FALSE(finding(r, "consensus"));  // analysis: lists only the formation

  // no distances anywhere: refused where the analysis is asked for
  try {
    (void)world_from_yaml(square("analysis: [formation]\n"), "bare.yaml");
    FAIL("a formation analysis without distances loaded");
  } catch (const WorldError& e) {
    CHECK(has(e.what(), "bare.yaml:"));
    CHECK(has(e.what(), "the formation analysis needs each pair's distance"));
  }
}

// Before: leader_follower's formation analysis measured formed: false in summary.json's analyses,
// and neither `swarmbox run` nor report.html said a word of it.
TEST_CASE("the formation analysis states its verdict: formed, or not formed and by how much") {
  const World formed_world = lab_world("robotarium/formation_control.yaml");
  const RunResult formed = simulate(formed_world);
  const Finding* f = finding(formed, "formation");
  REQUIRE(f);
  CHECK(f->achieved);
  CHECK(f->outcome == "formed");
  CHECK(has(f->statements.at(0), "formation: formed: every listed pair within 0.02 m of its distance"));
  check_lines_are_findings(formed_world, formed);

  const World leader = lab_world("robotarium/leader_follower.yaml", {{"time.duration", "10"}});
  const RunResult lagging = simulate(leader);
  f = finding(lagging, "formation");
  REQUIRE(f);
  CHECK_FALSE(f->achieved);
  CHECK(f->outcome == "not_formed");
  CHECK(has(f->statements.at(0), "formation: NOT formed: a listed pair is "));
  CHECK(has(f->shortfall, "not formed (error "));
  check_lines_are_findings(leader, lagging);
  const std::vector<std::string> unchecked = unchecked_outcomes(leader, lagging);
  REQUIRE(unchecked.size() == 1);
  CHECK(unchecked[0] == "its formation analysis: " + f->shortfall);
}

// Before: a hexagon formation driven by step(u) read "consensus: connected: all meet at the mean …
// Predicted point (…), reached within 0.55 m": a meeting that never happened, stated first.
TEST_CASE("an analysis attached by default to the caller's controls says why, what it assumes, and what happened") {
  const World w = world_from_yaml(
      "name: square\ntime: {dt: 0.02, duration: 4}\nphysics: euler\nrobots:\n  - model: single_integrator\n"
      "    radius: 0\n    position: [[1, 0], [0, 1], [-1, 0], [0, -1]]\n"
      "network: {type: graph, edges: [[0, 1], [1, 2], [2, 3], [3, 0]]}\n",
      "square.yaml");
  Simulation sim(w);
  sim.drive_with("caller's controls");
  while (!sim.done()) sim.step(Controls(sim.size()));  // the robots hold their square
  const RunResult r = sim.result();
  const Finding* f = finding(r, "consensus");
  REQUIRE(f);
  CHECK_FALSE(f->achieved);
  CHECK(f->outcome == "not_reached");
  const std::string& verdict = f->statements.at(0);
  CAPTURE(verdict);
  CHECK(verdict.rfind("consensus: NOT reached within the run: the disagreement went from 1 to 1 m (100%)", 0) == 0);
  CHECK(has(verdict, "not reached: a robot ends 1 m from it"));
  CHECK_FALSE(has(verdict, ", reached within"));
  REQUIRE(f->assumptions.size() == 1);
  CHECK(has(f->assumptions[0], "attached by default: the world has a network of single-integrator robots"));
  CHECK(has(f->assumptions[0], "it assumes the robots follow the Laplacian protocol u = −k L p (k = 1)"));
  check_lines_are_findings(sim.world(), r);
  CHECK(unchecked_outcomes(sim.world(), r).at(0) == "its consensus analysis: " + f->shortfall);
}

TEST_CASE("a split, a contact block and a met consensus are each stated once, in the finding's words") {
  const std::string split_world =
      "name: split\ntime: {dt: 0.01, duration: 20}\nphysics: euler\nrobots:\n  - model: single_integrator\n"
      "    radius: 0\n    position: [[0, 0], [0.1, 0.1], [0.2, 0], [0.3, 0.1], [0.4, 0], [1.3, 0.1], [2.2, 0], "
      "[2.3, 0.1], [2.4, 0]]\nnetwork: {type: radius, rho: 1}\ncontroller: {type: consensus}\n";
  const World world = world_from_yaml(split_world, "split.yaml");
  const RunResult r = simulate(world);
  const Finding* f = finding(r, "consensus");
  REQUIRE(f);
  CHECK(f->outcome == "split");
  CHECK_FALSE(f->achieved);
  CHECK(has(f->shortfall, "the network split at t = "));
  CHECK(has(f->shortfall, "2 groups at the end"));
  CHECK(f->assumptions.empty());  // the world's own law drove it
  check_lines_are_findings(world, r);
  CHECK(summary_json(world, r)["consensus"]["measured"]["rate_not_comparable_label"].get<std::string>().rfind(
            "network split at t = ", 0) == 0);

  const World met = lab_world("consensus_all_to_all_5.yaml", {{"physics", "euler"}});
  const RunResult m = simulate(met);
  f = finding(m, "consensus");
  REQUIRE(f);
  CHECK(f->outcome == "reached");
  CHECK(f->achieved);
  CHECK(f->shortfall.empty());
  CHECK(unchecked_outcomes(met, m).empty());
  CHECK(summary_json(met, m)["findings"][0]["shortfall"].is_null());
}

TEST_CASE("a flock that never aligns is said so, and swarmbox test lists it unless a check holds it") {
  for (const bool held : {true, false}) {
    CAPTURE(held);
    std::vector<Override> sets{{"time.duration", "2"}, {"physics", "euler"}};
    if (!held) sets.push_back({"expect", "[no_collision]"});
    const World w = lab_world("flocking_circle_complete.yaml", sets);  // its expect: holds it to alignment
    Simulation sim(w);
    sim.drive_with("python: zeros");
    while (!sim.done()) sim.step(Controls(sim.size()));
    const RunResult r = sim.result();
    const Finding* f = finding(r, "flocking");
    REQUIRE(f);
    CHECK(f->outcome == "not_aligned");
    CHECK(has(f->shortfall, "the velocities are not aligned within "));
    REQUIRE(f->assumptions.size() == 1);
    CHECK(has(f->assumptions[0], "the world's own flocking law did not drive the run (python: zeros did)"));
    check_lines_are_findings(sim.world(), r);
    CHECK(unchecked_outcomes(sim.world(), r).size() == (held ? 0u : 1u));
  }
}

// Before: "aligned from t = 0 s" for a flock that started at rest and never aligned again (the first
// crossing of the tolerance, not when it held); the same for consensus and the expectations.
TEST_CASE("aligned from, and below tolerance from, mean from when it held to the end") {
  const std::string flock =
      "name: spread\ntime: {dt: 0.1, duration: 3}\nphysics: euler\nrobots:\n  - model: double_integrator\n"
      "    radius: 0\n    position: [[0, 0], [1, 0], [2, 0]]\nnetwork: {type: complete}\n"
      "expect: [{flock: {aligned: {within: 3, tolerance: 1e-3}}}]\n";
  const std::string meet =
      "name: drift\ntime: {dt: 0.1, duration: 3}\nphysics: euler\nrobots:\n  - model: single_integrator\n"
      "    radius: 0\n    position: [[0, 0], [0.0001, 0]]\nnetwork: {type: complete}\n"
      "expect: [{consensus: {within: 3, tolerance: 1e-3}}]\n";
  for (const std::string& yaml : {flock, meet}) {
    const World w = world_from_yaml(yaml, "w.yaml");
    Simulation sim(w);
    sim.drive_with("caller's controls");
    // below tolerance at t = 0, pushed apart for a second, then left alone
    while (!sim.done()) {
      Controls u(sim.size());
      if (sim.state().time < 1.0) u.set(1, {0.5, 0.0});
      sim.step(u);
    }
    const RunResult r = sim.result();
    if (r.flocking) {
      CHECK_FALSE(r.flocking->time_aligned);
      CHECK(finding(r, "flocking")->outcome == "not_aligned");
    } else {
      REQUIRE(r.consensus);
      CHECK_FALSE(r.consensus->time_to_consensus);
      CHECK(finding(r, "consensus")->outcome == "not_reached");
    }
    const std::vector<CheckResult> checks = check_expectations(w, r);
    REQUIRE(checks.size() == 1);
    CHECK_FALSE(checks[0].passed);
  }
}

// Before: consensus_graph_two_pairs read "consensus: reached" for two pairs that met apart.
TEST_CASE("a graph in components has no common point, however each component meets") {
  const World w = lab_world("consensus_graph_two_pairs.yaml");
  const RunResult r = simulate(w);
  const Finding* f = finding(r, "consensus");
  REQUIRE(f);
  CHECK(f->outcome == "components_met");
  CHECK_FALSE(f->achieved);
  CHECK(has(f->statements.at(0), "consensus: NO common point: the graph at t = 0 has 2 components; each met at its own point"));
  CHECK_FALSE(has(f->statements.at(0), "reached"));
  CHECK(has(f->shortfall, "no common point: the graph at t = 0 has 2 components, each met at its own"));
}

// Before: "no_collision between walls: no contact (closest clearance −0.1221 m)", the overlap of two
// robots the check is not about.
TEST_CASE("a no_collision check that passes gives the clearance of the pairs it checks") {
  const World w = lab_world("robotarium/consensus.yaml");
  const RunResult r = simulate(w);
  REQUIRE(r.collisions.robot_robot > 0);  // the robots overlap (euler), the walls are never touched
  const std::vector<CheckResult> checks = check_expectations(w, r);
  REQUIRE_FALSE(checks.empty());
  CHECK(checks[0].passed);
  CHECK(has(checks[0].message, "no contact (closest clearance "));
  CHECK_FALSE(has(checks[0].message, "clearance -"));
  CHECK(has(checks[0].message, std::to_string(r.collisions.closest_robot_wall.clearance).substr(0, 4)));
}

// Before: swarm_navigation's first contact was "at t = 0 s between robots 2 and 166" under "No warnings".
TEST_CASE("bodies that overlap at the start are warned of, and subtitles list only the terms that act") {
  const RunResult crowd = simulate(lab_world("swarm_navigation.yaml", {{"time.duration", "0.1"}}));
  bool warned = false;
  for (const std::string& w : crowd.warnings) warned = warned || has(w, "overlap at the start (t = 0)");
  CHECK(warned);
  for (const std::string& w : simulate(lab_world("consensus_all_to_all_5.yaml")).warnings)
    CHECK_FALSE(has(w, "at the start (t = 0)"));
  // the unicycle tracker's gains are no single integrator's; a separation of gain 0 is no term
  CHECK_FALSE(has(describe_parameters(lab_world("single_integrator_point_obstacle.yaml")), "k₁"));
  CHECK(has(describe_parameters(lab_world("unicycle_point_obstacle.yaml")), "k₁"));
  CHECK_FALSE(has(describe_parameters(lab_world("flocking_r1r2_5.yaml")), "separation"));
  CHECK_FALSE(has(describe_parameters(lab_world("flocking_olfati_saber_free.yaml")), "c₁β"));  // no obstacles
  CHECK(has(describe_parameters(lab_world("flocking_olfati_saber_obstacles.yaml")), "c₁β"));
}
