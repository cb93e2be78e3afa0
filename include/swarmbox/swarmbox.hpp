#pragma once
// swarmbox as a library, the core of it: worlds, the simulation loop, controllers and metrics of
// your own, neighbour queries, collision validation and every output `swarmbox run` writes
// (docs/api.md). Kept light — neither Eigen nor the JSON library — so that a consumer's file
// parses it in about as long as the standard headers it needs. Behind their own headers:
//   swarmbox/run_result.hpp         what a run concludes (Simulation::result(), simulate())
//   <nlohmann/json.hpp>             to read Simulation::summary()
//   swarmbox/analysis/analysis.hpp  analyses of your own (their conclude() takes a RunResult)
//   swarmbox/all.hpp                every public header (the built-in laws, the graph matrices)
#include "swarmbox/controller.hpp"
#include "swarmbox/metric.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/outputs/verdicts.hpp"
#include "swarmbox/sim/collision.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/sim/pairs.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/vec2.hpp"
#include "swarmbox/version.hpp"
#include "swarmbox/world.hpp"
#include "swarmbox/world_files/world_loader.hpp"
