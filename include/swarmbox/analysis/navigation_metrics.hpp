#pragma once
// What a navigation run concludes: did each robot reach the goal, and if it stopped elsewhere,
// where, and at what kind of stationary point of U (the classic failure of potential fields).
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// A robot is at rest at an equilibrium when both ‖∇U‖ and its speed are below this.
constexpr double kEquilibriumTolerance = 1e-4;

/// A point where ∇U ≈ 0, classified by the eigenvalues of U's Hessian there.
struct StationaryPoint {
  Vec2 position;
  double distance_to_goal = 0.0;  ///< [m]
  double potential = 0.0;         ///< U there
  double hessian_eigenvalues[2] = {0.0, 0.0};
  const char* kind = "degenerate";  ///< minimum | saddle | maximum | degenerate
};

/// The kind of stationary point at p, from a central-difference Hessian of U.
StationaryPoint classify_stationary_point(const PotentialFieldSpec& spec, const std::vector<Obstacle>& obstacles,
                                          Vec2 p);

struct RobotNavigation {
  double final_distance = 0.0;                ///< ‖p(T) − g‖ [m]
  bool reached = false;                       ///< final_distance ≤ goal_tolerance
  std::optional<double> time_reached;         ///< first time within goal_tolerance [s]
  double final_gradient_norm = 0.0;           ///< ‖∇U(p(T))‖
  double final_speed = 0.0;                   ///< measured over the last step, ‖p(T) − p(T−dt)‖/dt [m/s]
  bool at_equilibrium = false;                ///< at rest where ‖∇U‖ < kEquilibriumTolerance
  bool blocked = false;                       ///< at rest where ∇U still pushes: held by a contact
  std::optional<StationaryPoint> rest_point;  ///< set when at equilibrium
};

struct NavigationOutcome {
  std::vector<RobotNavigation> robots;
  bool all_reached() const;
  bool all_at_equilibrium() const;
  std::optional<double> time_all_reached() const;  ///< when the last robot first got within tolerance
  double max_final_distance() const;
};

/// Follows a potential-field run step by step.
class NavigationTracker {
 public:
  NavigationTracker(const World& world, const PotentialFieldSpec& spec);
  void observe(const State& state);
  NavigationOutcome finish(const State& final_state) const;

 private:
  const World& world_;
  const PotentialFieldSpec& spec_;
  std::vector<std::optional<double>> time_reached_;
  std::vector<Vec2> previous_, current_;  // positions at the last two steps
};

}  // namespace swarmbox
