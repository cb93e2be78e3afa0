#pragma once
// Whether bodies, not a control law, set where robots ended: the evidence the consensus and flocking
// verdicts read before they say "blocked by contact" or "packed by contact".
#include <cmath>
#include <cstdint>

namespace swarmbox {

/// How far from touching (|clearance|) still counts as resting on each other, as a fraction of the
/// contact distance 2·r: Box2D lets resting bodies overlap by its slop (5 mm), never much more.
inline constexpr double kContactBand = 0.1;

/// The closest robots sit at the sum of their radii: resting on each other, not apart and not
/// passing through each other (as bodies do under Euler, which has no contact forces). Never for
/// point robots.
inline bool at_contact_distance(double robot_clearance, double max_radius) {
  return max_radius > 0.0 && std::isfinite(robot_clearance) &&
         std::abs(robot_clearance) <= kContactBand * 2.0 * max_radius;
}

/// The first step of the last quarter of a run of `steps` steps (t ≥ 3T/4).
inline std::int64_t last_quarter_start(std::int64_t steps) {
  return steps - steps / 4;
}

}  // namespace swarmbox
