#include "swarmbox/control/unicycle_mapping.hpp"

#include <cmath>

namespace swarmbox {

Vec2 projected_point(Vec2 position, double heading, double l) {
  return {position.x + l * std::cos(heading), position.y + l * std::sin(heading)};
}

UnicycleVelocity si_to_unicycle(double heading, Vec2 u, double l) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * u.x + s * u.y, (-s * u.x + c * u.y) / l};
}

Vec2 unicycle_to_si(double heading, UnicycleVelocity u, double l) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {u.v * c - l * u.omega * s, u.v * s + l * u.omega * c};
}

}  // namespace swarmbox
