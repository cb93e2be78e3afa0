#include "swarmbox/outputs/verdicts.hpp"

#include <algorithm>
#include <sstream>

#include "swarmbox/analysis/start_warnings.hpp"
#include "swarmbox/outputs/summary_json.hpp"

namespace swarmbox {
namespace {

// How often and how much the barrier certificate stepped in, and where it could not.
std::string safety_verdict(const World& world, const SafetyReport& s) {
  std::ostringstream out;
  const double dt = world.time.dt;
  out << "barrier certificate: changed the inputs at " << s.steps_changed << " of " << s.steps << " steps";
  if (s.robot_steps_changed > 0)
    out << " (" << s.robot_steps_changed << " robot inputs, mean change "
        << s.total_change / static_cast<double>(s.robot_steps_changed) << " m/s, largest " << s.max_change
        << " m/s at t = " << static_cast<double>(s.max_change_step) * dt << " s, robot " << s.max_change_robot << ")";
  if (s.infeasible == 0) {
    out << "; every QP feasible";
  } else {
    out << "; " << s.infeasible << " robot QP" << (s.infeasible == 1 ? "" : "s")
        << " infeasible, the first at t = " << static_cast<double>(*s.first_infeasible_step) * dt << " s (robot "
        << s.first_infeasible_robot << "): its bounds relaxed to no approach";
  }
  return out.str();
}

}  // namespace

std::vector<std::string> run_verdicts(const World& world, const RunResult& result) {
  std::vector<std::string> lines{collision_verdict(world, result)};
  if (result.box2d && !result.box2d->agrees())
    lines.push_back("note: Box2D's contact events and the geometric check disagree on some pairs (see summary.json)");
  // each analysis's own words, then what it assumed (findings.hpp)
  for (const Finding& f : result.findings) {
    lines.insert(lines.end(), f.statements.begin(), f.statements.end());
    for (const std::string& a : f.assumptions) lines.push_back(f.analysis + " analysis: " + a);
  }
  if (const std::string imperfect = imperfections_of(world); !imperfect.empty() && (result.consensus || result.flocking))
    lines.push_back("over an imperfect network: " + imperfect + " (predictions are the ideal network's)");
  if (result.safety) lines.push_back(safety_verdict(world, *result.safety));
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
