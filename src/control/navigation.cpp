#include "swarmbox/control/navigation.hpp"

#include <cmath>

#include "swarmbox/control/potential.hpp"

namespace swarmbox {

Vec2 navigation_velocity(const PotentialFieldSpec& spec, const std::vector<Obstacle>& obstacles, Vec2 p) {
  // u = −∇U
  Vec2 u = -potential_gradient(spec, obstacles, p);
  const double s = norm(u);
  if (s > spec.vmax) u = (spec.vmax / s) * u;
  return u;
}

Vec2 unicycle_tracking(const PotentialFieldSpec& spec, Vec2 reference_velocity, double speed, double heading) {
  const double v_ref = norm(reference_velocity);
  const double theta_ref = std::atan2(reference_velocity.y, reference_velocity.x);
  // u₁ = −K₁(v − v_ref)
  const double u1 = -spec.k1 * (speed - v_ref);
  // u₂ = −K₂ atan(tan((θ − θ_ref)/2)): the heading error wrapped to (−π/2, π/2], halved
  const double u2 = -spec.k2 * std::atan(std::tan((heading - theta_ref) / 2.0));
  return {u1, u2};
}

void potential_field_controls(const PotentialFieldSpec& spec, const World& world, const State& state, Controls& u) {
  for (std::size_t i = 0; i < state.size(); ++i) {
    const Vec2 reference = navigation_velocity(spec, world.obstacles, state.position(i));
    const Vec2 ui = world.robots[i].model == Model::unicycle
                        ? unicycle_tracking(spec, reference, state.speed[i], state.heading[i])
                        : reference;
    u.ux[i] = ui.x;
    u.uy[i] = ui.y;
  }
}

}  // namespace swarmbox
