#pragma once
// metrics.csv: the controller's measures over time at full precision — consensus disagreement;
// flocking velocity disagreement, network components and closest pair — one row per sampled
// time. `swarmbox compare` overlays them across runs; users plot them as they like.
#include <string>

#include "swarmbox/simulation.hpp"

namespace swarmbox {

/// Column names of metrics.csv for consensus and flocking runs.
inline constexpr const char* kConsensusMetricsHeader = "t,disagreement";
inline constexpr const char* kFlockingMetricsHeader = "t,velocity_disagreement,components,min_separation";

/// The file's text; empty when the run's controller measures nothing over time.
std::string metrics_csv(const RunResult& result);

}  // namespace swarmbox
