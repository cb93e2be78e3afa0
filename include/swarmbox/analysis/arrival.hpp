#pragma once
// Did each robot get to its own goal (go_to_goal) or pose (go_to_pose), when, and how far off did
// it end: the navigation question for laws whose robots each have a target of their own.
#include <optional>
#include <vector>

#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Each robot's target, and what counts as there.
struct ArrivalSpec {
  std::vector<Vec2> goals;        ///< one per robot [m]
  std::vector<double> headings;   ///< one per robot [rad]; empty: positions only
  double tolerance = 0.05;        ///< [m]
  double heading_tolerance = 0.2; ///< [rad]
};

/// The world's law's targets: go_to_goal's goals, go_to_pose's poses; nullopt for other laws.
std::optional<ArrivalSpec> arrival_spec_of(const World& world);

struct RobotArrival {
  bool reached = false;                       ///< within tolerance (and heading tolerance) at the end
  std::optional<double> time_reached;         ///< first time within both [s]
  double final_error = 0.0;                   ///< ‖p(T) − g‖ [m]
  std::optional<double> final_heading_error;  ///< |θ(T) − θ_g| wrapped to [0, π] [rad], for poses
};

struct ArrivalOutcome {
  ArrivalSpec spec;
  std::vector<RobotArrival> robots;
  std::size_t reached() const;
  /// When the last robot first got there; nullopt unless every robot did.
  std::optional<double> time_all_reached() const;
  double max_final_error() const;
};

class ArrivalTracker {
 public:
  explicit ArrivalTracker(ArrivalSpec spec);
  void observe(const State& s);
  ArrivalOutcome finish(const State& final_state) const;

 private:
  bool there(const State& s, std::size_t i) const;
  ArrivalSpec spec_;
  std::vector<std::optional<double>> first_;
};

}  // namespace swarmbox
