#include "swarmbox/control/unicycle_mapping.hpp"

#include <cmath>
#include <numbers>

namespace swarmbox {

Vec2 projected_point(Vec2 position, double heading, double l) {
  return {position.x + l * std::cos(heading), position.y + l * std::sin(heading)};
}

UnicycleVelocity si_to_unicycle(double heading, Vec2 u, double l) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * u.x + s * u.y, (-s * u.x + c * u.y) / l};
}

UnicycleVelocity map_to_unicycle(const SiToUnicycleMapping& mapping, double heading, Vec2 u) {
  if (mapping.kind == SiToUnicycleMapping::Kind::projection) return si_to_unicycle(heading, u, mapping.projection_distance);
  const double c = std::cos(heading), s = std::sin(heading);
  const double along = c * u.x + s * u.y, across = -s * u.x + c * u.y;
  return {mapping.linear_velocity_gain * along, mapping.angular_velocity_limit * std::atan2(across, along) / (std::numbers::pi / 2.0)};
}

Vec2 unicycle_to_si(double heading, UnicycleVelocity u, double l) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {u.v * c - l * u.omega * s, u.v * s + l * u.omega * c};
}

}  // namespace swarmbox
