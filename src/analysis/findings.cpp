// Every analysis's finding on a run, gathered in the order `swarmbox run` prints them, with what each
// assumed when the world's own law did not drive the run; and the formation analysis's own words.
#include <algorithm>
#include <sstream>

#include "swarmbox/analysis/findings.hpp"
#include "swarmbox/run_result.hpp"

namespace swarmbox {
namespace {

bool requested(const World& world, AnalysisRequest::Kind kind) {
  return world.analyses && std::any_of(world.analyses->begin(), world.analyses->end(),
                                       [&](const AnalysisRequest& a) { return a.kind == kind; });
}

// Why an analysis whose predictions are another law's is here, and what it takes for granted.
std::string attached_because(const World& world, AnalysisRequest::Kind kind, const std::string& prediction_of) {
  std::ostringstream out;
  if (requested(world, kind))
    out << "requested by the world's analysis:";
  else if (!world.driven_by.empty() && controller_type(world.controller) != "none")
    out << "the world's own " << controller_type(world.controller) << " law did not drive the run ("
        << world.driven_by << " did)";
  else
    out << "attached by default: the world has a network of "
        << (kind == AnalysisRequest::Kind::consensus ? "single-integrator" : "double-integrator") << " robots";
  out << "; it assumes the robots follow " << prediction_of
      << ": the predictions are that law's, for comparison; what it measured is this run's";
  return out.str();
}

// Whose distances the formation analysis holds the run to, when not its own formation law's as it ran.
std::string formation_assumption(const World& world) {
  const bool own_law = std::holds_alternative<FormationSpec>(world.controller);
  if (world.analyses)
    for (const AnalysisRequest& a : *world.analyses)
      if (a.kind == AnalysisRequest::Kind::formation && !a.distances.empty())
        return "requested by the world's analysis: it holds this run's pairs to the distances given there";
  if (own_law && !world.driven_by.empty())
    return "the world's formation law did not drive the run (" + world.driven_by +
           " did): it holds this run's pairs to that law's distances";
  if (const auto* law = std::get_if<CustomControllerSpec>(&world.controller); law && !law->formation_distances.empty())
    return "attached by default: the '" + law->type + "' law reads target distances (its distances key), so the run " +
           "is judged as a formation, max |‖p_j − p_i‖ − d_ij| over the network's pairs, not as a meeting";
  return "";
}

std::string formation_verdict(const FormationOutcome& o) {
  std::ostringstream out;
  out << "formation: ";
  if (o.formed())
    out << "formed: every listed pair within " << o.tolerance << " m of its distance";
  else
    out << "NOT formed: a listed pair is " << o.final_error << " m off its distance at the end (tolerance "
        << o.tolerance << " m)";
  out << "; error " << o.initial_error << " -> " << o.final_error << " m";
  if (o.time_formed) out << ", first within tolerance at t = " << *o.time_formed << " s";
  if (o.measured_ahead > 0.0)
    out << ". Measured at the points " << o.measured_ahead
        << " m ahead of the axles, the ones the law drives through controller.mapping";
  return out.str();
}

Finding formation_finding(const World& world, const FormationOutcome& o) {
  Finding f;
  f.analysis = "formation";
  f.statements = {formation_verdict(o)};
  f.achieved = o.formed();
  f.outcome = f.achieved ? "formed" : "not_formed";
  if (!f.achieved) {
    std::ostringstream why;
    why << "not formed (error " << o.final_error << " m at the end, tolerance " << o.tolerance << " m)";
    f.shortfall = why.str();
  }
  if (const std::string why = formation_assumption(world); !why.empty()) f.assumptions.push_back(why);
  return f;
}

}  // namespace

// "0–4, 7, 9–11": a group's robots as ranges, at most six of them before "… (N robots)"
std::string robot_ranges(const std::vector<int>& members) {
  std::ostringstream out;
  std::size_t ranges = 0, k = 0;
  for (; k < members.size() && ranges < 6; ++ranges) {
    std::size_t end = k;
    while (end + 1 < members.size() && members[end + 1] == members[end] + 1) ++end;
    out << (ranges ? ", " : "") << members[k];
    if (end > k) out << "–" << members[end];
    k = end + 1;
  }
  if (k < members.size()) out << ", … (" << members.size() << " robots)";
  return out.str();
}

std::string for_comparison(const std::string& prediction_of) {
  return "predicted by " + prediction_of + ", for comparison: another law drove the run";
}

std::vector<Finding> findings_of(const World& world, const RunResult& r) {
  std::vector<Finding> out;
  if (r.navigation) out.push_back(navigation_finding(world, *r.navigation));
  if (r.arrival) out.push_back(arrival_finding(*r.arrival));
  if (r.formation) out.push_back(formation_finding(world, *r.formation));
  if (r.consensus) {
    Finding f = consensus_finding(*r.consensus);
    if (!r.consensus->prediction_of.empty())
      f.assumptions.push_back(attached_because(world, AnalysisRequest::Kind::consensus, r.consensus->prediction_of));
    out.push_back(std::move(f));
  }
  if (r.flocking) {
    Finding f = flocking_finding(*r.flocking);
    if (!r.flocking->prediction_of.empty())
      f.assumptions.push_back(attached_because(world, AnalysisRequest::Kind::flocking, r.flocking->prediction_of));
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace swarmbox
