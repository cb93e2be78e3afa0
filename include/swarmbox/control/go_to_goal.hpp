#pragma once
// Each robot to its own goal (GoToGoalSpec, world.hpp): Robotarium's single-integrator position
// controller and its control-Lyapunov unicycle position controller.
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// u_i for every robot of `world` at state s: single integrators (or the law's view through a
/// mapping) a clipped proportional velocity; kinematic unicycles (v, ω) as their inputs take it.
void go_to_goal_controls(const GoToGoalSpec& spec, const World& world, const State& s, Controls& u);

}  // namespace swarmbox
