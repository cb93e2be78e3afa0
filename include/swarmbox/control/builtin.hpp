#pragma once
// The built-in laws (potential_field, consensus, flocking) behind the same Controller interface as
// the user's own.
#include <memory>

#include "swarmbox/controller.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Fills u (already sized to the robot count) with the world's built-in law at the state's step.
/// `network` is the world's network, up to date with the state (null when the world has none).
/// Throws std::logic_error for a world whose controller is not built in.
void compute_controls(const World& world, const State& state, const Network* network, Controls& u);

/// The controller a run of this world uses: the built-in law (reading `network`, which the loop
/// keeps up to date), a fresh instance from the user's factory, or null when the world names none.
std::unique_ptr<Controller> make_controller(const World& world, const Network* network);

}  // namespace swarmbox
