#pragma once
// Potential-field navigation: each robot descends U = U_att + Σ U_rep (potential.hpp).
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// The control a single integrator applies: u = −∇U, with ‖u‖ saturated at vmax.
Vec2 navigation_velocity(const PotentialFieldSpec& spec, const std::vector<Obstacle>& obstacles, Vec2 p);

/// The unicycle tracker: with v_ref = ‖−∇U‖ (saturated at vmax) and θ_ref = atan2 of −∇U,
/// u₁ = −K₁(v − v_ref) and u₂ = −K₂·atan(tan((θ − θ_ref)/2)).
Vec2 unicycle_tracking(const PotentialFieldSpec& spec, Vec2 reference_velocity, double speed, double heading);

/// Fills u(k) for every robot of a potential-field world.
void potential_field_controls(const PotentialFieldSpec& spec, const World& world, const State& state, Controls& u);

}  // namespace swarmbox
