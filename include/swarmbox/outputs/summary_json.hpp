#pragma once
// summary.json: what a run concludes — the world's settings, each robot's initial and final state,
// collisions and clearances, and the controller's outcome (for navigation: the goal block).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "swarmbox/analysis/findings.hpp"  // the analyses' own words, once declared here
#include "swarmbox/outputs/verdicts.hpp"  // collision_verdict, once declared here
#include "swarmbox/run_result.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// summary.json's `schema_version`: raised when a key is renamed, removed or changes shape (adding
/// keys keeps it). docs/summary.schema.json is the schema; docs/outputs.md explains it.
inline constexpr int kSummarySchemaVersion = 1;

Json summary_json(const World& world, const RunResult& result);

/// The graph block: N, directed, A, D, L, eigenvalues, λ₂, components, spanning tree.
Json graph_json(const GraphAnalysis& graph);

/// The consensus block: the prediction and what the run measured, side by side.
Json consensus_json(const ConsensusOutcome& outcome);


/// The flocking block: alignment against the prediction, separation, fragmentation, tracking.
Json flocking_json(const FlockingOutcome& outcome);


}  // namespace swarmbox
