#include "swarmbox/outputs/verdicts.hpp"

#include <sstream>

#include "swarmbox/analysis/start_warnings.hpp"
#include "swarmbox/outputs/summary_json.hpp"

namespace swarmbox {

std::vector<std::string> run_verdicts(const World& world, const RunResult& result) {
  std::vector<std::string> lines{collision_verdict(world, result)};
  if (result.box2d && !result.box2d->agrees())
    lines.push_back("note: Box2D's contact events and the geometric check disagree on some pairs (see summary.json)");
  if (result.navigation)
    for (std::string& line : navigation_verdicts(world, *result.navigation)) lines.push_back(std::move(line));
  if (result.consensus) lines.push_back(consensus_verdict(*result.consensus));
  if (result.flocking) lines.push_back(flocking_verdict(*result.flocking));
  return lines;
}

std::vector<std::string> run_warnings(const World& world, const RunResult& result) {
  std::vector<std::string> lines;
  if (result.consensus && !result.consensus->predicted.stable)
    lines.push_back(consensus_dt_warning(world.time.dt, result.consensus->predicted.dt_bound));
  lines.insert(lines.end(), result.warnings.begin(), result.warnings.end());
  return lines;
}

}  // namespace swarmbox
