#pragma once
// What a consensus run concludes, side by side with what the graph predicts: where the robots
// meet and how fast their disagreement decays.
#include <optional>
#include <vector>

#include "swarmbox/analysis/spectral.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

struct ConsensusOutcome {
  GraphAnalysis graph;             ///< of the network at t = 0
  ConsensusPrediction predicted;   ///< from that graph and the initial positions
  std::vector<Vec2> final_points;  ///< the centroid of each predicted group at the end
  double point_error = 0.0;        ///< max distance between a predicted point and its group's final centroid [m]
  Vec2 initial_centroid, final_centroid;
  /// max_i ‖p_i − centroid of i's group‖ [m]
  double initial_disagreement = 0.0, final_disagreement = 0.0;
  std::optional<double> time_to_consensus;  ///< first time the disagreement is below the tolerance [s]
  std::optional<double> measured_rate;      ///< −slope of ln(disagreement) over the fit window [1/s]
  double fit_from = 0.0, fit_to = 0.0;      ///< the fit window [s]
  std::vector<double> times, disagreement;  ///< the decay, for the figure
};

/// The disagreement of positions around the centroids of the given groups.
double disagreement(const State& state, const std::vector<std::vector<int>>& groups);

class ConsensusTracker {
 public:
  ConsensusTracker(const World& world, const ConsensusSpec& spec);
  void observe(const State& state);
  ConsensusOutcome finish(const State& final_state) const;

 private:
  const World& world_;
  const ConsensusSpec& spec_;
  ConsensusOutcome outcome_;  // the prediction, filled at construction
  std::int64_t stride_;
};

}  // namespace swarmbox
