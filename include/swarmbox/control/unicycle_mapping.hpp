#pragma once
// The near-identity diffeomorphism between single integrators and kinematic unicycles
// (Robotarium's create_si_to_uni_mapping and create_uni_to_si_dynamics): a unicycle at p with
// heading θ is seen as the point l ahead of its axle, which moves like a single integrator.
#include "swarmbox/sim/drive.hpp"
#include "swarmbox/vec2.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// p + l (cos θ, sin θ).
Vec2 projected_point(Vec2 position, double heading, double l);

/// The (v, ω) that moves the projected point with velocity u:
/// v = cos θ uₓ + sin θ u_y, ω = (−sin θ uₓ + cos θ u_y)/l.
UnicycleVelocity si_to_unicycle(double heading, Vec2 u, double l);

/// The (v, ω) that the mapping makes of u: si_to_unicycle for a projection, else the heading map
/// v = k_v (cos θ, sin θ)·u, ω = ω_max atan2((−sin θ, cos θ)·u, (cos θ, sin θ)·u)/(π/2).
UnicycleVelocity map_to_unicycle(const SiToUnicycleMapping& mapping, double heading, Vec2 u);

/// The projected point's velocity under (v, ω): (v cos θ − l ω sin θ, v sin θ + l ω cos θ).
Vec2 unicycle_to_si(double heading, UnicycleVelocity u, double l);

}  // namespace swarmbox
