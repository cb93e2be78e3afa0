#pragma once
// The near-identity diffeomorphism between single integrators and kinematic unicycles
// (Robotarium's create_si_to_uni_mapping and create_uni_to_si_dynamics): a unicycle at p with
// heading θ is seen as the point l ahead of its axle, which moves like a single integrator.
#include "swarmbox/sim/drive.hpp"
#include "swarmbox/vec2.hpp"

namespace swarmbox {

/// p + l (cos θ, sin θ).
Vec2 projected_point(Vec2 position, double heading, double l);

/// The (v, ω) that moves the projected point with velocity u:
/// v = cos θ uₓ + sin θ u_y, ω = (−sin θ uₓ + cos θ u_y)/l.
UnicycleVelocity si_to_unicycle(double heading, Vec2 u, double l);

/// The projected point's velocity under (v, ω): (v cos θ − l ω sin θ, v sin θ + l ω cos θ).
Vec2 unicycle_to_si(double heading, UnicycleVelocity u, double l);

}  // namespace swarmbox
