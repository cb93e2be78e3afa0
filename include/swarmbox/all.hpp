#pragma once
// Every public header of swarmbox: the core (swarmbox.hpp) with what a run concludes
// (run_result.hpp), the built-in analyses and their graph matrices (Eigen), the built-in laws and
// summary.json. Costs a consumer's file twice the core's compile time.
#include "swarmbox/analysis/analysis.hpp"
#include "swarmbox/analysis/analysis_plan.hpp"
#include "swarmbox/analysis/consensus_metrics.hpp"
#include "swarmbox/analysis/flocking_metrics.hpp"
#include "swarmbox/analysis/navigation_metrics.hpp"
#include "swarmbox/analysis/spectral.hpp"
#include "swarmbox/control/consensus.hpp"
#include "swarmbox/control/flocking.hpp"
#include "swarmbox/control/navigation.hpp"
#include "swarmbox/control/potential.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/sim/adjacency.hpp"
#include "swarmbox/swarmbox.hpp"
