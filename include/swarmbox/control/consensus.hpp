#pragma once
// Consensus of single integrators over the world's network, with optional repulsion between robots
// that hear each other.
#include "swarmbox/sim/network.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Fills u(k): form sum, u_i = k Σ_j a_ij (p_j − p_i) robot by robot (on a complete network
/// k (Σ_j p_j − N p_i), the mean instead of N² terms); form laplacian, U = −k L P with Eigen.
/// Repulsion adds −β ∇U_rep(p_i − p_j) for every j that i hears.
void consensus_controls(const ConsensusSpec& spec, const State& state, const Network& network, Controls& u);

}  // namespace swarmbox
