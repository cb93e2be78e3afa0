#pragma once
// Reynolds flocking of double integrators: alignment (R1), cohesion (R2), separation (R3) over the
// network, and optional tracking of a moving reference. On a complete network alignment and cohesion
// cost O(N) (the means: Σ_j (v_j − v_i) = N (v̄ − v_i)); on a radius network every term runs over the
// grid's neighbour lists.
#include "swarmbox/sim/network.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// v_ref at time t: [−Rω sin ωt, Rω cos ωt].
Vec2 circle_reference_velocity(const CircleReference& reference, double t);

/// Fills u(k) for every robot.
void flocking_controls(const FlockingSpec& spec, const State& state, const Network& network, Controls& u);

}  // namespace swarmbox
