#pragma once
// Which analyses follow a run, with what parameters: chosen by the question, not by the law.
//   - `analysis:` in the world: those, whatever drives the robots.
//   - else a built-in law: its own (a potential field: navigation; consensus; flocking).
//   - else (a registered law, Python or C++, or the caller's controls): what the robots and their
//     network imply: single integrators with a network → consensus; double integrators with one →
//     flocking.
// The analyses measure whatever drove the robots. Predictions belong to a law (the consensus
// point and rate of the Laplacian protocol, a symmetric flock's constant mean velocity): when that
// law did not drive the run they are kept, labelled as its prediction, for comparison.
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/analysis/arrival.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

struct AnalysisPlan {
  std::optional<PotentialFieldSpec> navigation;
  std::optional<ConsensusSpec> consensus;
  std::optional<FlockingSpec> flocking;
  std::optional<ArrivalSpec> arrival;  ///< go_to_goal's and go_to_pose's own targets
  std::optional<FormationSpec> formation;  ///< the formation law's distances
  /// Whose predictions the analyses show: "" when the world's own law drove the run (they are its
  /// own), else e.g. "the Laplacian protocol u = −k L p (k = 1)", shown "for comparison".
  std::string consensus_prediction_of, flocking_prediction_of;
  /// The world's analyses registered by the user (register_analysis, analysis.hpp), in its order.
  std::vector<std::string> registered;
  bool empty() const { return !navigation && !consensus && !flocking && !arrival && !formation && registered.empty(); }
};

AnalysisPlan plan_analyses(const World& world);

/// "consensus", "flocking", "navigation" or "" (none): the first of the plan's analyses, what a
/// study's outcome columns and compare's panels follow.
std::string main_analysis(const AnalysisPlan& plan);

}  // namespace swarmbox
