#pragma once
// What a consensus run concludes, side by side with what the graph predicts: where the robots
// meet and how fast their disagreement decays.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/analysis/law_points.hpp"
#include "swarmbox/analysis/spectral.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

class Network;

/// Bodies in contact, not the network, stopped consensus: through the last quarter of the run the
/// closest robots sat at the sum of their radii while the disagreement stayed above tolerance and
/// decayed at under half the predicted rate.
struct ContactBlock {
  double distance = 0.0;  ///< centre distance of the closest robots at the end (their clearance + 2·r_max) [m]
  double radii = 0.0;     ///< the contact distance, 2·r_max [m]
  double since = 0.0;     ///< the closest robots touched from this time on [s]
};

/// A radius network that broke apart as the robots moved: the prediction from t = 0's graph no
/// longer holds, and the robots meet (if at all) group by group.
struct NetworkSplit {
  double at = 0.0;                       ///< first sampled time the network had more components than at t = 0 [s]
  int most_components = 0;               ///< the most it was in
  std::vector<std::vector<int>> groups;  ///< the components at the end, each sorted, by their first robot
  std::vector<Vec2> points;              ///< each group's centroid at the end [m]
  std::vector<double> spreads;           ///< each group's max distance of a robot from its centroid at the end [m]
};

/// A radius network whose links at the end are not those of t = 0 (the robots moved in or out of
/// range): the rate predicted from t = 0's graph is not the decay the run had.
struct NetworkChange {
  std::size_t links_at_start = 0, links_at_end = 0;  ///< undirected links
  std::size_t gained = 0, lost = 0;                  ///< links at the end not at the start, and the reverse
};

struct ConsensusOutcome {
  GraphAnalysis graph;             ///< of the network at t = 0
  ConsensusPrediction predicted;   ///< from that graph and the initial positions
  std::vector<Vec2> final_points;  ///< the centroid of each predicted group at the end
  /// max over the robots of the distance from a robot to its predicted group's point at the end [m]:
  /// the robots, not their centroid (which the law keeps wherever they go)
  double point_error = 0.0;
  std::optional<NetworkSplit> split;  ///< set when a radius network broke apart during the run
  std::optional<NetworkChange> network_changed;  ///< set when a radius network ended with other links
  Vec2 initial_centroid, final_centroid;
  /// max_i ‖p_i − centroid of i's group‖ [m]
  double initial_disagreement = 0.0, final_disagreement = 0.0;
  std::optional<double> time_to_consensus;  ///< since when the disagreement stayed below the tolerance, to the end [s]
  std::optional<double> measured_rate;      ///< −slope of ln(disagreement) over the fit window [1/s]
  double fit_from = 0.0, fit_to = 0.0;      ///< the fit window [s]
  std::vector<double> times, disagreement;  ///< the decay, for the figure
  bool repulsion = false;                   ///< the robots repel each other: they settle apart, no decay to fit
  std::optional<ContactBlock> blocked;      ///< set when contact, not the graph, stopped the robots
  double tolerance = 0.0;                   ///< "consensus reached" within this [m]
  /// Every position above is of the points this far ahead of the axles, the ones the law drives
  /// through controller.mapping [m]; 0: of the robots' positions
  double measured_ahead = 0.0;
  /// Whose prediction `predicted` is, when that law did not drive the run (analysis_plan.hpp);
  /// "" when it did
  std::string prediction_of;
  /// The fitted rate measures the graph (and can be set beside the prediction) only when there is
  /// one and the bodies let the robots meet.
  bool rate_comparable() const { return measured_rate && !blocked && !split && !network_changed; }
  /// Every robot starts where its group meets (e.g. robots that listen to no one, each its own
  /// group): there is no decay to fit and no time to consensus to speak of.
  bool nothing_to_agree_on() const { return initial_disagreement == 0.0; }
};

/// The disagreement of positions around the centroids of the given groups.
double disagreement(const State& state, const std::vector<std::vector<int>>& groups);

class ConsensusTracker {
 public:
  ConsensusTracker(const World& world, const ConsensusSpec& spec);
  /// `robot_clearance`: the step's closest robot–robot clearance (the collision monitor's), the
  /// evidence of contact; +∞ when not known.
  /// `network`: the world's network at this step (nullptr: none); a lossless radius network's
  /// components are counted at every sample, so a split is seen when it happens.
  void observe(const State& state, double robot_clearance = INFINITY, const Network* network = nullptr);
  ConsensusOutcome finish(const State& final_state) const;
  /// whether it reads the robots' headings (to place the law's points ahead of the axles)
  bool reads_headings() const { return points_.ahead() > 0.0; }

  /// Every stride()-th step (and the last) is sampled for the series.
  std::int64_t stride() const { return stride_; }
  /// The stride of a run of `steps` steps.
  static std::int64_t stride_for(std::int64_t steps);

 private:
  std::optional<ContactBlock> contact_block(const ConsensusOutcome& outcome) const;

  const World& world_;
  const ConsensusSpec& spec_;
  ConsensusOutcome outcome_;  // the prediction, filled at construction
  std::int64_t stride_;
  double max_radius_ = 0.0;
  std::optional<double> touching_since_;  // the closest robots have sat at contact distance since then [s]
  double last_clearance_ = INFINITY;      // at the last observed step [m]
  bool tracks_components_ = false;        // a lossless radius network: its pieces change as robots move
  int initial_components_ = 1;
  std::optional<NetworkSplit> split_;     // at its first sign; groups filled at the last step
  std::vector<std::uint64_t> links_at_start_;  // i·N + j, i < j, sorted: a radius network's at t = 0
  std::optional<NetworkChange> changed_;  // its links at the last step, when not those
  std::vector<std::uint32_t> parent_;
  mutable LawPoints points_;              // what it measures: the points the law drives (its scratch)
};

}  // namespace swarmbox
