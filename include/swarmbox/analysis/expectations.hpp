#pragma once
// Judging a run against its world's `expect:` (expectation.hpp). The expectations analysis
// observes every step for what the checks need (when each robot first came within its goal's
// tolerance, when the swarm first agreed or aligned, whether the network ever split, the built-in
// metrics' statistics); check_expectations compares that with the bounds, in the world's order.
//
//   const RunResult r = swarmbox::simulate(world);
//   for (const CheckResult& c : swarmbox::check_expectations(world, r)) CHECK_MESSAGE(c.passed, c.message);
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/expectation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

struct RunResult;

/// What the run showed for one check (the one at the same place in ExpectSpec::checks).
struct CheckEvidence {
  std::vector<std::optional<double>> first_within;  ///< reach_goal: per checked robot, first time within tolerance [s]
  std::vector<double> final_distance;               ///< reach_goal: per checked robot, at the end [m]
  std::optional<double> first_below;                ///< consensus, aligned: since when below tolerance, to the end [s]
  double final_value = 0.0;                         ///< consensus, aligned: the measure at the end
  int max_components = 1;                           ///< flock connected: the most pieces the network was in
  std::optional<double> split_at;                   ///< flock connected: when it first split [s]
  // metric (a built-in one: disagreement, velocity_disagreement), over every step
  double final = 0.0, min = 0.0, max = 0.0, mean = 0.0;
  std::int64_t steps = 0;
};

/// Each check of the world's `expect:` judged on the run: passed, and what was measured against
/// the bound. Empty when the world expects nothing.
std::vector<CheckResult> check_expectations(const World& world, const RunResult& result);

/// What the world's own analyses measured as not achieved that no check of its `expect:` holds it
/// to: "its formation analysis: not formed (…)". swarmbox test prints each under the scenario, so a
/// pass never hides an analysis' failing verdict (unchecked_outcomes.cpp).
std::vector<std::string> unchecked_outcomes(const World& world, const RunResult& result);

/// The checked robots of a reach_goal check: its list, or every robot.
std::vector<std::size_t> checked_robots(const World& world, const Expectation& check);

}  // namespace swarmbox
