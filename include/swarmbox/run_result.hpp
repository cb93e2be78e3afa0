#pragma once
// What a run concludes (Simulation::result(), simulate()): collisions, each analysis's outcome, the
// user's metrics, the expectations' evidence. Apart from simulation.hpp because the outcomes bring
// Eigen (the consensus analysis's graph matrices) and the JSON library with them.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "swarmbox/analysis/arrival.hpp"
#include "swarmbox/analysis/consensus_metrics.hpp"
#include "swarmbox/analysis/expectations.hpp"
#include "swarmbox/analysis/findings.hpp"
#include "swarmbox/analysis/flocking_metrics.hpp"
#include "swarmbox/analysis/formation_outcome.hpp"
#include "swarmbox/analysis/navigation_metrics.hpp"
#include "swarmbox/analysis/user_metrics.hpp"
#include "swarmbox/control/safety_filter.hpp"
#include "swarmbox/sim/collision.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// What a run concludes (so far, while it goes).
struct RunResult {
  State initial, final;
  Controls final_controls;  ///< u at the last state observed (at the end: evaluated at the final state)
  CollisionReport collisions;
  std::optional<Box2DCrossCheck> box2d;  ///< Box2D's own contact events, beside geometry's
  std::optional<NavigationOutcome> navigation;
  std::optional<ArrivalOutcome> arrival;  ///< each robot and its own target (go_to_goal, go_to_pose)
  std::optional<ConsensusOutcome> consensus;
  std::optional<FlockingOutcome> flocking;
  std::optional<FormationOutcome> formation;  ///< the network's pairs against the world's distances
  std::optional<PotentialFieldSpec> navigation_spec;  ///< the goal and field the navigation analysis judged by
  std::vector<MetricSeries> metrics;                  ///< the user's own: the world's metrics, the controller's
  /// What the world's registered analyses (analysis.hpp) concluded, each under its name: summary.json's analyses
  std::vector<std::pair<std::string, Json>> analyses;
  /// What the run showed for each check of the world's `expect:` (check_expectations judges it)
  std::vector<CheckEvidence> expectations;
  std::optional<SafetyReport> safety;  ///< what the `safety:` filter did
  /// What each analysis concluded, in its own words (findings.hpp): every surface prints these
  std::vector<Finding> findings;
  std::vector<std::string> warnings;
};

}  // namespace swarmbox
