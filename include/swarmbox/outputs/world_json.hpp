#pragma once
// A world's settings as JSON: the controller's parameters and the network, as summary.json and the
// Python module report them.
#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// {"type": ..., and every parameter of the law with its default filled in}; a user controller's
/// keys as written in the world file.
Json controller_json(const ControllerSpec& spec);

/// {"type": complete | graph | radius, "directed": ..., "rho": ...}, or null without a network.
Json network_json(const std::optional<NetworkSpec>& network);

}  // namespace swarmbox
