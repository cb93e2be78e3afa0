#include "swarmbox/control/go_to_goal.hpp"

#include <cmath>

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

}  // namespace swarmbox
