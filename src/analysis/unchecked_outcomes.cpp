// The outcomes a world's analyses judged not achieved that its expect: does not check: swarmbox
// test says them beside a pass, so "pass" never stands for "the law did what its analysis expects".
#include <algorithm>
#include <sstream>

#include "swarmbox/analysis/expectations.hpp"
#include "swarmbox/run_result.hpp"

namespace swarmbox {
namespace {

bool checks(const World& world, Expectation::Kind kind, bool connected = false) {
  if (!world.expect) return false;
  return std::any_of(world.expect->checks.begin(), world.expect->checks.end(), [&](const Expectation& c) {
    return c.kind == kind && (!connected || c.connected);
  });
}

bool checks_metric(const World& world, const std::string& prefix) {
  if (!world.expect) return false;
  return std::any_of(world.expect->checks.begin(), world.expect->checks.end(), [&](const Expectation& c) {
    return c.kind == Expectation::Kind::metric && c.metric.rfind(prefix, 0) == 0;
  });
}

}  // namespace

std::vector<std::string> unchecked_outcomes(const World& world, const RunResult& r) {
  std::vector<std::string> out;
  if (r.consensus && !r.consensus->nothing_to_agree_on() && !checks(world, Expectation::Kind::consensus)) {
    const ConsensusOutcome& c = *r.consensus;
    std::ostringstream s;
    if (c.split)
      s << "its consensus analysis: the network split at t = " << c.split->at << " s";
    else if (!c.time_to_consensus)
      s << "its consensus analysis: no consensus within the run (disagreement " << c.final_disagreement
        << " m at the end, tolerance " << c.tolerance << " m)";
    if (!s.str().empty()) out.push_back(s.str());
  }
  if (r.flocking && r.flocking->final_components > 1 && !checks(world, Expectation::Kind::flock, true)) {
    std::ostringstream s;
    s << "its flocking analysis: fragmented, " << r.flocking->final_components << " groups at the end";
    out.push_back(s.str());
  }
  if (r.navigation && !r.navigation->all_reached() && !checks(world, Expectation::Kind::reach_goal)) {
    std::ostringstream s;
    s << "its navigation analysis: not every robot reached its goal (farthest " << r.navigation->max_final_distance()
      << " m at the end)";
    out.push_back(s.str());
  }
  for (const auto& [name, result] : r.analyses)
    if (name == "formation" && result.value("formed", true) == false && !checks_metric(world, "formation")) {
      std::ostringstream s;
      s << "its formation analysis: not formed (error " << result.value("final_error", 0.0) << " m at the end, tolerance "
        << result.value("tolerance", 0.0) << " m)";
      out.push_back(s.str());
    }
  return out;
}

}  // namespace swarmbox
