#include "swarmbox/sim/drive.hpp"

#include <algorithm>
#include <cmath>

namespace swarmbox {

const DriveSpec& drive_of(const World& world, std::size_t i) {
  static const DriveSpec none;
  const auto group = static_cast<std::size_t>(world.robots[i].group);
  return group < world.drives.size() ? world.drives[group] : none;
}

Vec2 footprint_of(const World& world, const State& s, std::size_t i) {
  const double d = drive_of(world, i).footprint_offset;
  if (d == 0.0) return s.position(i);
  return {s.x[i] + d * std::cos(s.heading[i]), s.y[i] + d * std::sin(s.heading[i])};
}

UnicycleVelocity from_wheel_speeds(const DriveSpec& d, double left, double right) {
  return {d.wheel_radius * (left + right) / 2.0, d.wheel_radius * (right - left) / d.axle_length};
}

Vec2 to_wheel_speeds(const DriveSpec& d, UnicycleVelocity u) {
  const double r2 = 2.0 * d.wheel_radius;
  return {(2.0 * u.v - d.axle_length * u.omega) / r2, (2.0 * u.v + d.axle_length * u.omega) / r2};
}

UnicycleVelocity drive_velocity(const DriveSpec& d, Model model, Vec2 u) {
  const bool wheels = model == Model::differential_drive;
  UnicycleVelocity out = wheels && d.wheel_inputs ? from_wheel_speeds(d, u.x, u.y) : UnicycleVelocity{u.x, u.y};
  out.v = std::clamp(out.v, -d.speed_limit, d.speed_limit);
  out.omega = std::clamp(out.omega, -d.turn_rate_limit, d.turn_rate_limit);
  if (!wheels || !std::isfinite(d.wheel_speed_limit)) return out;
  Vec2 w = to_wheel_speeds(d, out);
  const double fastest = std::max(std::abs(w.x), std::abs(w.y));
  if (fastest <= d.wheel_speed_limit) return out;
  if (d.wheel_saturation == DriveSpec::WheelSaturation::scale) {
    const double factor = d.wheel_speed_limit / fastest;  // the same for both: the curvature is kept
    w = {w.x * factor, w.y * factor};
  } else {
    w = {std::clamp(w.x, -d.wheel_speed_limit, d.wheel_speed_limit),
         std::clamp(w.y, -d.wheel_speed_limit, d.wheel_speed_limit)};
  }
  return from_wheel_speeds(d, w.x, w.y);
}

Vec2 input_for(const DriveSpec& d, Model model, UnicycleVelocity u) {
  if (model == Model::differential_drive && d.wheel_inputs) return to_wheel_speeds(d, u);
  return {u.v, u.omega};
}

}  // namespace swarmbox
