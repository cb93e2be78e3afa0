// Verdicts that cannot lie: when bodies in contact, not the law, decide where robots end, the
// consensus and flocking verdicts say so and the numbers that assume point robots are flagged; the
// flocking separations at the end and over the last quarter, on a case computed by hand.
#include <doctest/doctest.h>

#include <string>

#include "support.hpp"
#include "swarmbox/outputs/summary_json.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// the lab's all-to-all consensus of five robots, with bodies or without
RunResult all_to_all(const std::string& physics, const std::string& radius) {
  return simulate(lab_world("consensus_all_to_all_5.yaml", {{"physics", physics}, {"robots[0].radius", radius}}));
}

}  // namespace

TEST_CASE("a consensus jammed by Box2D bodies is reported blocked at the radii and its rate not comparable") {
  const World world = lab_world("consensus_all_to_all_5.yaml", {{"physics", "box2d"}, {"robots[0].radius", "0.05"}});
  const RunResult r = simulate(world);
  REQUIRE(r.consensus.has_value());
  const ConsensusOutcome& o = *r.consensus;
  // the jam itself: the disagreement stalls far above tolerance, the fitted rate far below 5.13/s
  CHECK(o.final_disagreement > 0.05);
  REQUIRE(o.measured_rate.has_value());
  CHECK(*o.measured_rate < 0.5);
  REQUIRE(o.blocked.has_value());
  CHECK(o.blocked->distance == doctest::Approx(0.10).epsilon(0.1));  // two radii, less Box2D's slop
  CHECK(o.blocked->radii == doctest::Approx(0.10));
  CHECK(o.blocked->since < 0.75 * world.time.duration);
  CHECK_FALSE(o.rate_comparable());

  const std::string verdict = consensus_verdict(o);
  CAPTURE(verdict);
  CHECK(contains(verdict, "BLOCKED by contact at 0.09"));
  CHECK(contains(verdict, "the bodies' radii stop consensus"));
  CHECK(contains(verdict, "use radius: 0 or physics: euler"));
  CHECK(contains(verdict, "The robots did not meet"));
  CHECK(contains(verdict, "not comparable"));
  CHECK_FALSE(contains(verdict, "reached within"));

  const Json measured = summary_json(world, r)["consensus"]["measured"];
  CHECK(measured["blocked"] == true);
  CHECK(measured["blocked_at"].get<double>() == doctest::Approx(o.blocked->distance));
  CHECK(measured["rate_comparable"] == false);
  CHECK(contains(measured["rate_not_comparable_because"].get<std::string>(), "contact"));
  CHECK(measured["rate_not_comparable_label"] == "blocked by contact");  // compare's legend
  CHECK(measured["rate"].get<double>() == doctest::Approx(*o.measured_rate));  // the old keys stay
}

TEST_CASE("point robots, or bodies that pass through each other, meet and keep the plain verdict") {
  // radius 0 under either physics, and radius 0.05 under Euler (no contact forces): all meet
  for (const auto& [physics, radius] : {std::pair{"euler", "0"}, {"box2d", "0"}, {"euler", "0.05"}}) {
    CAPTURE(physics);
    CAPTURE(radius);
    const RunResult r = all_to_all(physics, radius);
    const ConsensusOutcome& o = *r.consensus;
    CHECK_FALSE(o.blocked.has_value());
    CHECK(o.rate_comparable());
    CHECK(o.time_to_consensus.has_value());
    const std::string verdict = consensus_verdict(o);
    // what the robots did first, then the prediction
    CHECK(verdict.rfind("consensus: reached: the disagreement fell from ", 0) == 0);
    CHECK(contains(verdict, "Predicted (connected: all meet at the mean of the initial positions): point ("));
    CHECK(contains(verdict, "reached within"));
    CHECK_FALSE(contains(verdict, "BLOCKED"));
    CHECK_FALSE(contains(verdict, "not comparable"));
    const Json measured = summary_json(lab_world("consensus_all_to_all_5.yaml"), r)["consensus"]["measured"];
    CHECK(measured["blocked"] == false);
    CHECK(measured["blocked_at"].is_null());
    CHECK(measured["rate_comparable"] == true);
    CHECK(measured["rate_not_comparable_because"].is_null());
  }
}

TEST_CASE("R1 + R2 with bodies says contact, not the law, set the flock's packing") {
  for (const char* file : {"flocking_r1r2_5.yaml", "flocking_r1r2_10.yaml"}) {
    CAPTURE(file);
    const RunResult r = simulate(lab_world(file));
    const FlockingOutcome& o = *r.flocking;
    REQUIRE(o.packed_since.has_value());
    CHECK(o.contact_distance == doctest::Approx(0.2));
    CHECK(o.min_separation_final == doctest::Approx(0.2).epsilon(0.05));
    const std::string verdict = flocking_verdict(o);
    CAPTURE(verdict);
    CHECK(contains(verdict, "contact, not the law, set the final packing"));
    CHECK(contains(verdict, "R2 cohesion without separation draws point robots to one point"));
    CHECK(contains(verdict, "is the bodies' packing"));
    CHECK_FALSE(contains(verdict, "aligned from"));  // contacts keep the velocities apart: no claim of alignment
    CHECK(summary_json(lab_world(file), r)["flocking"]["packed_by_contact"] == true);
  }
  // the same flock as point robots contracts to one point, and separation (R3) keeps bodies apart:
  // neither is packed by contact
  for (const auto& [file, physics] :
       {std::pair{"flocking_r1r2_5.yaml", "euler"}, {"flocking_r1r2r3_5.yaml", "box2d"}}) {
    CAPTURE(file);
    const RunResult r = simulate(lab_world(file, {{"physics", physics}}));
    CHECK_FALSE(r.flocking->packed_since.has_value());
    CHECK_FALSE(contains(flocking_verdict(*r.flocking), "contact, not the law"));
    CHECK(summary_json(lab_world(file), r)["flocking"]["packed_by_contact"] == false);
  }
}

TEST_CASE("flocking separation is reported over the run, at the end and over the last quarter") {
  // no gains: robot 1 drifts away from robot 0 at 1 m/s, so the distance is 2 + t exactly
  const World world = world_from_yaml(R"(name: drift apart
time: {dt: 0.01, duration: 4}
physics: euler
robots:
  - {model: double_integrator, radius: 0, position: [[0, 0], [2, 0]], velocity: [[0, 0], [1, 0]]}
network: {type: complete}
controller: {type: flocking, alpha: 0, beta: 0, gamma: 0}
)",
                                      "drift.yaml");
  const RunResult r = simulate(world);
  const FlockingOutcome& o = *r.flocking;
  CHECK(o.min_separation == doctest::Approx(2.0).epsilon(1e-12));               // t = 0
  CHECK(o.min_separation_final == doctest::Approx(6.0).epsilon(1e-12));         // t = 4
  CHECK(o.min_separation_last_quarter == doctest::Approx(5.0).epsilon(1e-12));  // t = 3
  const Json f = summary_json(world, r)["flocking"];
  CHECK(f["min_separation"].get<double>() == doctest::Approx(2.0));
  CHECK(f["min_separation_final"].get<double>() == doctest::Approx(6.0));
  CHECK(f["min_separation_last_quarter"].get<double>() == doctest::Approx(5.0));
  CHECK(f["packed_by_contact"] == false);
  CHECK(contains(flocking_verdict(o),
                 "closest robots 2 m apart over the run, 6 m at the end, 5 m at the closest over "
                 "the last quarter"));
}
