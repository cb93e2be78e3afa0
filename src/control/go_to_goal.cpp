#include "swarmbox/control/go_to_goal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "swarmbox/sim/drive.hpp"

namespace swarmbox {

void go_to_goal_controls(const GoToGoalSpec& spec, const World& world, const State& s, Controls& u) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec2 error = spec.goals[i] - s.position(i);
    const Model model = world.robots[i].model;
    if (is_kinematic_unicycle(model)) {
      // v = k d cos(α − θ), ω = k_θ d sin(α − θ) (Robotarium's create_clf_unicycle_position_controller)
      const double d = norm(error);
      const double off = std::atan2(error.y, error.x) - s.heading[i];
      UnicycleVelocity vw{spec.gain * d * std::cos(off), spec.turn_gain * d * std::sin(off)};
      if (std::abs(vw.v) > spec.speed_limit) vw.v = std::copysign(spec.speed_limit, vw.v);
      u.set(i, input_for(drive_of(world, i), model, vw));
      continue;
    }
    // u = k (g − p), scaled down to the speed limit (Robotarium's create_si_position_controller)
    Vec2 v = spec.gain * error;
    const double speed = norm(v);
    if (speed > spec.speed_limit) v = (spec.speed_limit / speed) * v;
    u.set(i, v);
  }
}

namespace {

double wrap(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

}  // namespace

UnicycleVelocity GoToPoseLaw::clf(const World& world, const State& s, std::size_t i) const {
  // the error in the goal's frame: e its length, ϑ its bearing there, α the heading's offset from it
  const double goal_heading = spec_.headings[i];
  const Vec2 d = spec_.positions[i] - s.position(i);
  const double c = std::cos(-goal_heading), sn = std::sin(-goal_heading);
  const Vec2 err{c * d.x - sn * d.y, sn * d.x + c * d.y};
  const double e = norm(err);
  const double vartheta = std::atan2(err.y, err.x);
  const double alpha = wrap(vartheta - (s.heading[i] - goal_heading));
  const double sinc = std::abs(alpha) < 1e-6 ? 1.0 : std::sin(alpha) / alpha;
  const double gamma = spec_.approach_angle_gain;
  UnicycleVelocity vw{gamma * e * std::cos(alpha),
                      spec_.desired_angle_gain * alpha +
                          gamma * std::cos(alpha) * sinc * (alpha + spec_.rotation_error_gain * vartheta)};
  // both scaled down together to the law's wheel limit, on the robot's own wheels
  const DriveSpec& drive = drive_of(world, i);
  if (std::isfinite(spec_.wheel_speed_limit) && world.robots[i].model == Model::differential_drive) {
    const Vec2 w = to_wheel_speeds(drive, vw);
    const double fastest = std::max(std::abs(w.x), std::abs(w.y));
    if (fastest > spec_.wheel_speed_limit) {
      const double f = spec_.wheel_speed_limit / fastest;
      vw = {vw.v * f, vw.omega * f};
    }
  }
  return vw;
}

UnicycleVelocity GoToPoseLaw::hybrid(const State& s, std::size_t i) {
  Vec2 to_goal = spec_.positions[i] - s.position(i);
  const double distance = norm(to_goal);
  const double heading_error = wrap(spec_.headings[i] - s.heading[i]);
  if (approaching_[i] && distance > spec_.position_error - spec_.position_epsilon) {
    // approach: the displacement, capped at the speed limit, through the heading-angle map
    if (distance > spec_.velocity_magnitude_limit) to_goal = (spec_.velocity_magnitude_limit / distance) * to_goal;
    const double h = s.heading[i];
    const double along = std::cos(h) * to_goal.x + std::sin(h) * to_goal.y;
    const double across = -std::sin(h) * to_goal.x + std::cos(h) * to_goal.y;
    return {spec_.linear_velocity_gain * along,
            spec_.angular_velocity_limit * std::atan2(across, along) / (std::numbers::pi / 2.0)};
  }
  if (std::abs(heading_error) > spec_.rotation_error) {
    // rotate on the spot; approach again if it has drifted off
    approaching_[i] = distance > spec_.position_error ? 1 : 0;
    return {0.0, 2.0 * heading_error};
  }
  return {0.0, 0.0};
}

void GoToPoseLaw::compute(const World& world, const State& s, Controls& u) {
  if (approaching_.size() != s.size()) approaching_.assign(s.size(), 1);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const UnicycleVelocity vw = spec_.law == GoToPoseSpec::Law::clf ? clf(world, s, i) : hybrid(s, i);
    u.set(i, input_for(drive_of(world, i), world.robots[i].model, vw));
  }
}

void formation_controls(const FormationSpec& spec, const State& s, const Network& network, Controls& u) {
  const std::size_t n = s.size();
  const Neighbors& nb = network.neighbors();
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 v;
    const auto pull = [&](std::size_t j, double a) {
      const Vec2 e = s.position(j) - s.position(i);
      const double d = spec.distances[i * n + j];
      v += (spec.gain * a * (dot(e, e) - d * d)) * e;
    };
    if (network.complete()) {
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) pull(j, 1.0);
    } else {
      for (std::uint32_t e = nb.begin[i]; e < nb.begin[i + 1]; ++e) pull(nb.index[e], nb.weight.empty() ? 1.0 : nb.weight[e]);
    }
    const double speed = norm(v);
    if (speed > spec.speed_limit) v = (spec.speed_limit / speed) * v;
    u.set(i, v);
  }
}

}  // namespace swarmbox
