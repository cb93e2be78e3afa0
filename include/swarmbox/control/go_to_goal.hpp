#pragma once
// Each robot to its own goal (GoToGoalSpec, world.hpp): Robotarium's single-integrator position
// controller and its control-Lyapunov unicycle position controller; and its pose laws.
#include <cstdint>
#include <vector>

#include "swarmbox/sim/drive.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// u_i for every robot of `world` at state s: single integrators (or the law's view through a
/// mapping) a clipped proportional velocity; kinematic unicycles (v, ω) as their inputs take it.
void go_to_goal_controls(const GoToGoalSpec& spec, const World& world, const State& s, Controls& u);

/// u_i = k Σ_j a_ij (‖p_j − p_i‖² − d_ij²)(p_j − p_i) over the network's lists, clipped to the
/// speed limit (FormationSpec).
void formation_controls(const FormationSpec& spec, const State& s, const Network& network, Controls& u);

/// Robotarium's pose laws (create_pose_controller_clf, create_pose_controller_hybrid); the hybrid
/// one keeps each robot's phase (approaching, or turning on the spot) from step to step.
class GoToPoseLaw {
 public:
  explicit GoToPoseLaw(const GoToPoseSpec& spec) : spec_(spec) {}
  void compute(const World& world, const State& s, Controls& u);

 private:
  UnicycleVelocity clf(const World& world, const State& s, std::size_t i) const;
  UnicycleVelocity hybrid(const State& s, std::size_t i);
  GoToPoseSpec spec_;
  std::vector<std::uint8_t> approaching_;
};

}  // namespace swarmbox
