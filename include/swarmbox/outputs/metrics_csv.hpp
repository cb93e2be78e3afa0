#pragma once
// metrics.csv: the analyses' measures over time at full precision — consensus disagreement;
// flocking velocity disagreement, network components and closest pair; then the user's own
// metrics, a column each — one row per sampled time. `swarmbox compare` overlays them across runs;
// users plot them as they like.
#include <string>

#include "swarmbox/simulation.hpp"

namespace swarmbox {

/// The file's text; empty when nothing was measured over time.
std::string metrics_csv(const RunResult& result);

}  // namespace swarmbox
