#pragma once
// The robot models and their explicit Euler discretization, x(k+1) = x(k) + dt·f(x(k), u(k)).
// Positions always advance with the state's (vx, vy) at step k; what else a model carries
// (a unicycle's v and θ, a double integrator's velocity) advances in advance_internal().
#include <cstddef>

#include "swarmbox/sim/pending_headings.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

inline const DriveSpec kNoDriveLimits{};

/// Makes the state's velocity fields describe step k once u(k) is known:
/// a single integrator moves with ṗ = u, so its velocity is the control itself; a kinematic
/// unicycle or differential drive with v (cos θ, sin θ), v after its drive's limits.
/// With `pending`, an integrator's heading is noted there (set_velocity).
void apply_commanded_velocity(Model model, std::size_t i, const Controls& u, State& s,
                              const DriveSpec& drive = kNoDriveLimits, PendingHeadings* pending = nullptr);

/// Advances everything but the position by one step: unicycle v += dt·u₁, θ += dt·u₂;
/// double integrator v += dt·u; kinematic unicycle θ += dt·ω. Single integrators have no internal state.
void advance_internal(Model model, double dt, std::size_t i, const Controls& u, State& s,
                      const DriveSpec& drive = kNoDriveLimits, PendingHeadings* pending = nullptr);

/// One whole Euler step of robot i: p += dt·v(k), then advance_internal().
void euler_step(Model model, double dt, std::size_t i, const Controls& u, State& s,
                const DriveSpec& drive = kNoDriveLimits, PendingHeadings* pending = nullptr);

/// Sets the derived speed and heading from (vx, vy); the heading is kept while at rest. With
/// `pending`, the heading is only noted there, for PendingHeadings::settle().
void set_velocity(std::size_t i, Vec2 v, State& s, PendingHeadings* pending = nullptr);

}  // namespace swarmbox
