#pragma once
// Kinematic unicycles and differential drives: what a robot's inputs make it do, after its limits
// (DriveSpec, world.hpp). The wheel equations are those of Robotarium's GRITSbot (docs/worlds.md).
#include <cstddef>

#include "swarmbox/state.hpp"
#include "swarmbox/vec2.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// A kinematic unicycle's velocities: along its heading [m/s] and about it [rad/s].
struct UnicycleVelocity {
  double v = 0.0;
  double omega = 0.0;
};

/// The drive of robot i: its group's, or the default (no limits) where the world lists none.
const DriveSpec& drive_of(const World& world, std::size_t i);

/// Where robot i's collision circle is: its position, or ahead of its axle by its footprint offset.
Vec2 footprint_of(const World& world, const State& s, std::size_t i);

/// (v, ω) = (r (ω_L + ω_R)/2, r (ω_R − ω_L)/L).
UnicycleVelocity from_wheel_speeds(const DriveSpec& d, double left, double right);
/// (ω_L, ω_R) = ((2v − Lω)/(2r), (2v + Lω)/(2r)).
Vec2 to_wheel_speeds(const DriveSpec& d, UnicycleVelocity u);

/// What a kinematic robot drives with for its input u = (ux, uy): the input read as (v, ω) (wheel
/// speeds converted), v and ω clipped to their limits, a differential drive's wheels saturated.
UnicycleVelocity drive_velocity(const DriveSpec& d, Model model, Vec2 u);

/// The input that asks a kinematic robot for (v, ω): its wheel speeds when it takes them, else (v, ω).
Vec2 input_for(const DriveSpec& d, Model model, UnicycleVelocity u);

}  // namespace swarmbox
