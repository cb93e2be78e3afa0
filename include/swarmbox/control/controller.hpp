#pragma once
// The one entry point the simulation loop calls: u(k) = controller(World, State).
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Fills u (already sized to the robot count) with every robot's control at the state's step.
void compute_controls(const World& world, const State& state, Controls& u);

}  // namespace swarmbox
