#pragma once
// What a flocking run concludes: did the velocities align, and on what (next to the prediction),
// how close robots came, whether the ρ-network fragmented, how well the flock tracked its reference.
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/analysis/lattice_metrics.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// One piece of a flock whose network broke apart: its robots and how they move at the end.
struct FlockFragment {
  std::vector<int> robots;   ///< sorted
  Vec2 centroid;             ///< [m]
  Vec2 mean_velocity;        ///< [m/s]
  double velocity_spread = 0.0;  ///< max ‖v_i − its mean‖ over its robots [m/s]
};

struct FlockingOutcome {
  Vec2 initial_mean_velocity, final_mean_velocity;
  /// The common velocity theory predicts: with symmetric neighbours and no reference every term of
  /// Σ_i u_i cancels, so the mean velocity is the mean initial velocity throughout.
  std::optional<Vec2> predicted_velocity;
  double velocity_error = 0.0;  ///< ‖final mean velocity − prediction‖ [m/s]
  /// max_i ‖v_i − v̄‖ [m/s]
  double initial_velocity_disagreement = 0.0, final_velocity_disagreement = 0.0;
  std::optional<double> time_aligned;  ///< since when the velocity disagreement stayed below tolerance, to the end [s]
  double cohesion_radius = 0.0;        ///< max_i ‖p_i − p̄‖ at the end [m]
  double min_separation = INFINITY;    ///< smallest centre distance between two robots over the run [m]
  double min_clearance = INFINITY;     ///< the same, surface to surface [m]
  /// The centre distance of the closest robots at the end (the last observed step), and the smallest over the last
  /// quarter of the run (t ≥ 3T/4): the spacing the law settled at, not the closest pair the start happened to have [m]
  double min_separation_final = INFINITY, min_separation_last_quarter = INFINITY;
  /// The law itself keeps robots apart (R3 separation γ > 0, or Olfati-Saber's lattice); without
  /// that, R2 cohesion draws point robots to one point.
  bool law_separates = false;
  double contact_distance = 0.0;  ///< 2·r_max: where the closest bodies touch [m]
  /// Contact, not the law, set the final packing: the closest robots sat at the sum of their radii
  /// from this time [s] through the whole last quarter of the run.
  std::optional<double> packed_since;
  int final_components = 1;  ///< of the network at the end
  int max_components = 1;    ///< the most pieces it was ever in
  int initial_components = 1;  ///< of the network at t = 0
  std::optional<double> fragmented_at;  ///< first time it had more pieces than at t = 0 [s]
  /// the pieces at the end, when the network ended in more than one: each aligns (if at all) on its
  /// own, and the flock's prediction holds only for the mean of them all
  std::vector<FlockFragment> fragments;
  // reference tracking, when there is one
  std::optional<double> tracking_error;  ///< ‖v̄ − v_ref‖ at the end [m/s]
  /// ‖v̄ − H v_ref‖ at the end, H ≈ k/(k + iω) (its exact discrete form): the error left once the
  /// first-order lag of the mean velocity (every other term cancels in the sum) is accounted for [m/s]
  std::optional<double> steady_state_error;
  std::optional<double> centroid_path_radius;   ///< mean radius of the centroid's path over its last turn [m]
  std::optional<double> predicted_path_radius;  ///< ≈ R·k/√(k² + ω²), from that lag (discrete form) [m]
  // the goal, when the flock navigates to one
  std::optional<double> goal_distance;  ///< ‖centroid − g‖ at the end [m]
  std::optional<double> time_at_goal;   ///< first time the centroid was within the goal's tolerance [s]
  double goal_tolerance = 0.0;          ///< [m]
  // Olfati-Saber's law: how close the flock is to an α-lattice
  std::optional<LatticeOutcome> lattice;
  double tolerance = 0.0;     ///< "aligned" within this [m/s]
  std::string prediction_of;  ///< whose predictions these are, when that law did not run; "" when it did
  // time series, decimated, for the figures
  std::vector<double> times, velocity_disagreement, components, separation;
};

class FlockingTracker {
 public:
  FlockingTracker(const World& world, const FlockingSpec& spec);
  /// `robot_clearance`: the step's closest robot–robot clearance; `obstacle_contacts`: the
  /// robot–obstacle contact episodes so far (the collision monitor has both).
  void observe(const State& state, const Network& network, double robot_clearance, std::int64_t obstacle_contacts = 0);
  FlockingOutcome finish(const State& final_state) const;

  /// Every stride()-th step (and the last) is sampled for the series.
  std::int64_t stride() const { return stride_; }
  /// The stride of a run of `steps` steps.
  static std::int64_t stride_for(std::int64_t steps);

 private:
  const World& world_;
  const FlockingSpec& spec_;
  FlockingOutcome outcome_;
  std::int64_t stride_;
  double max_radius_ = 0.0;
  std::optional<double> touching_since_;  // the closest robots have sat at contact distance since then [s]
  std::vector<Vec2> centroid_path_;       // the centroid at every step of the last reference period
  std::vector<std::uint32_t> parent_;     // union–find scratch
  NeighborSearch alpha_search_;           // the α-net, when the network is not it already
  Neighbors alpha_net_;
};

}  // namespace swarmbox
