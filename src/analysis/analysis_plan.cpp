#include "swarmbox/analysis/analysis_plan.hpp"

#include <algorithm>
#include <sstream>

namespace swarmbox {
namespace {

bool all_robots(const World& world, Model model) {
  return !world.robots.empty() &&
         std::all_of(world.robots.begin(), world.robots.end(), [&](const Robot& r) { return r.model == model; });
}

AnalysisRequest request(AnalysisRequest::Kind kind) {
  AnalysisRequest a;
  a.kind = kind;
  return a;
}

std::vector<AnalysisRequest> implied_analyses(const World& world) {
  using Kind = AnalysisRequest::Kind;
  if (std::holds_alternative<PotentialFieldSpec>(world.controller)) return {request(Kind::navigation)};
  if (std::holds_alternative<ConsensusSpec>(world.controller)) return {request(Kind::consensus)};
  if (std::holds_alternative<FlockingSpec>(world.controller)) return {request(Kind::flocking)};
  // a formation law (the built-in one, or a user's that reads target distances): the formation analysis
  if (formation_targets(world)) return {request(Kind::formation)};
  if (!world.network) return {};
  if (all_robots(world, Model::single_integrator)) return {request(Kind::consensus)};
  if (all_robots(world, Model::double_integrator)) return {request(Kind::flocking)};
  return {};
}

// the world's own law of this kind, when it is the one that drove the run
template <class Spec>
const Spec* own_law(const World& world) {
  return std::get_if<Spec>(&world.controller);
}

std::string with_gain(const std::string& law, double gain) {
  std::ostringstream out;
  out << law << " (k = " << gain << ")";
  return out.str();
}

}  // namespace

AnalysisPlan plan_analyses(const World& world) {
  AnalysisPlan plan;
  const bool world_law_ran = world.driven_by.empty();
  // a law whose robots each have a target of their own: did each get there (whoever drove them)
  if (!world.analyses) plan.arrival = arrival_spec_of(world);
  for (const AnalysisRequest& a : world.analyses ? *world.analyses : implied_analyses(world)) {
    switch (a.kind) {
      case AnalysisRequest::Kind::consensus: {
        const ConsensusSpec* own = own_law<ConsensusSpec>(world);
        ConsensusSpec spec = own ? *own : ConsensusSpec{};
        if (a.gain) spec.gain = *a.gain;
        if (a.tolerance) spec.tolerance = *a.tolerance;
        if (!own)
          plan.consensus_prediction_of = with_gain("the Laplacian protocol u = −k L p", spec.gain);
        else if (!world_law_ran || a.gain)
          plan.consensus_prediction_of = with_gain("the world's consensus law", spec.gain);
        plan.consensus = spec;
        break;
      }
      case AnalysisRequest::Kind::flocking: {
        const FlockingSpec* own = own_law<FlockingSpec>(world);
        FlockingSpec spec = own ? *own : FlockingSpec{};
        if (a.tolerance) spec.tolerance = *a.tolerance;
        if (!own || !world_law_ran)
          plan.flocking_prediction_of = own ? "the world's flocking law" : "a symmetric law with no outside input";
        plan.flocking = spec;
        break;
      }
      case AnalysisRequest::Kind::formation: {
        const FormationSpec* own = std::get_if<FormationSpec>(&world.controller);
        FormationSpec spec = own ? *own : FormationSpec{};
        if (!a.distances.empty())
          spec.distances = a.distances;
        else if (!own && formation_targets(world))
          spec.distances = *formation_targets(world);
        if (a.tolerance) spec.tolerance = *a.tolerance;
        plan.formation = spec;
        break;
      }
      case AnalysisRequest::Kind::registered:
        plan.registered.push_back(a.name);
        break;
      case AnalysisRequest::Kind::navigation: {
        const PotentialFieldSpec* own = own_law<PotentialFieldSpec>(world);
        PotentialFieldSpec spec = own ? *own : PotentialFieldSpec{};
        if (!own) {
          if (const auto goal = goal_of(world)) spec.goal = *goal;
        }
        if (a.goal) spec.goal = *a.goal;
        if (a.tolerance) spec.goal_tolerance = *a.tolerance;
        plan.navigation = spec;
        break;
      }
    }
  }
  return plan;
}

std::string main_analysis(const AnalysisPlan& plan) {
  if (plan.navigation) return "navigation";
  if (plan.consensus) return "consensus";
  if (plan.flocking) return "flocking";
  return "";
}

}  // namespace swarmbox
