#pragma once
// The one entry point the simulation loop calls: u(k) = controller(World, State).
#include "swarmbox/sim/network.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Fills u (already sized to the robot count) with every robot's control at the state's step.
/// `network` is the world's network, up to date with the state (null when the world has none).
void compute_controls(const World& world, const State& state, const Network* network, Controls& u);

}  // namespace swarmbox
