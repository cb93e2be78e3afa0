// The outcomes a world's analyses judged not achieved that its expect: does not check: swarmbox
// test says them beside a pass, so "pass" never stands for "the law did what its analysis expects".
// The words are each analysis's own (RunResult::findings).
#include <algorithm>

#include "swarmbox/analysis/expectations.hpp"
#include "swarmbox/run_result.hpp"

namespace swarmbox {
namespace {

bool checks(const World& world, Expectation::Kind kind, bool connected = false, bool aligned = false) {
  if (!world.expect) return false;
  return std::any_of(world.expect->checks.begin(), world.expect->checks.end(), [&](const Expectation& c) {
    return c.kind == kind && (!connected || c.connected) && (!aligned || c.aligned);
  });
}

bool checks_metric(const World& world, const std::string& prefix) {
  if (!world.expect) return false;
  return std::any_of(world.expect->checks.begin(), world.expect->checks.end(), [&](const Expectation& c) {
    return c.kind == Expectation::Kind::metric && c.metric.rfind(prefix, 0) == 0;
  });
}

// whether the world's expect: holds the run to what this analysis looks for
bool checked(const World& world, const Finding& f) {
  if (f.analysis == "consensus") return checks(world, Expectation::Kind::consensus);
  if (f.analysis == "flocking")
    return f.outcome == "fragmented" ? checks(world, Expectation::Kind::flock, true)
                                     : checks(world, Expectation::Kind::flock, false, true);
  if (f.analysis == "navigation" || f.analysis == "arrival") return checks(world, Expectation::Kind::reach_goal);
  return checks_metric(world, f.analysis);
}

}  // namespace

std::vector<std::string> unchecked_outcomes(const World& world, const RunResult& r) {
  std::vector<std::string> out;
  for (const Finding& f : r.findings)
    if (!f.achieved && !checked(world, f)) out.push_back("its " + f.analysis + " analysis: " + f.shortfall);
  return out;
}

}  // namespace swarmbox
