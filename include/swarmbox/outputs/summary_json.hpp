#pragma once
// summary.json: what a run concludes — the world's settings, each robot's initial and final state,
// collisions and clearances, and the controller's outcome (for navigation: the goal block).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "swarmbox/outputs/verdicts.hpp"  // collision_verdict, once declared here
#include "swarmbox/run_result.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// summary.json's `schema_version`: raised when a key is renamed, removed or changes shape (adding
/// keys keeps it). docs/summary.schema.json is the schema; docs/outputs.md explains it.
inline constexpr int kSummarySchemaVersion = 1;

Json summary_json(const World& world, const RunResult& result);

/// One sentence per robot on how its navigation ended, e.g. that it rests at a local minimum.
std::vector<std::string> navigation_verdicts(const World& world, const NavigationOutcome& outcome);

/// The graph block: N, directed, A, D, L, eigenvalues, λ₂, components, spanning tree.
Json graph_json(const GraphAnalysis& graph);

/// The consensus block: the prediction and what the run measured, side by side.
Json consensus_json(const ConsensusOutcome& outcome);

/// One sentence comparing the consensus run with its prediction.
std::string consensus_verdict(const ConsensusOutcome& outcome);
/// Why the measured rate cannot be set beside the predicted one (summary.json's
/// rate_not_comparable_because): computed from the run, for every place that says it.
std::string rate_not_comparable_because(const ConsensusOutcome& outcome);

/// The flocking block: alignment against the prediction, separation, fragmentation, tracking.
Json flocking_json(const FlockingOutcome& outcome);
std::string flocking_verdict(const FlockingOutcome& outcome);


}  // namespace swarmbox
