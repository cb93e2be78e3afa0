#pragma once
// The user's own quantities over a run: the world's `metrics:` (registered functions) and what the
// controller reports (Controller::metrics), measured at every step; sampled like the other
// analyses' series for metrics.csv, summarised over every step for summary.json.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/metric.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

class Controller;

struct MetricSeries {
  std::string name;
  std::string source;                 ///< "world" (its metrics: list) or "controller"
  std::vector<double> times, values;  ///< sampled, at the times metrics.csv has
  double final = 0.0, min = 0.0, max = 0.0, mean = 0.0;  ///< over every observed step
  double time_of_min = 0.0, time_of_max = 0.0;           ///< the first time each was reached [s]
  std::int64_t steps = 0;                                ///< steps observed
};

class MetricsTracker {
 public:
  /// Samples every `stride`-th step (and the last): the other analyses' times, for metrics.csv.
  MetricsTracker(const World& world, std::int64_t stride);
  /// Measures the world's metrics at this state, and `controller`'s own when it drove the step.
  /// A non-finite value, a metric's exception or a controller whose names change is an error naming
  /// the metric and the step.
  void observe(const State& state, Controller* controller);
  std::vector<MetricSeries> finish() const { return series_; }

 private:
  void record(MetricSeries& m, double value, const State& s, bool sample);
  const World& world_;
  std::int64_t stride_;
  std::vector<MetricSeries> series_;  // the world's, then the controller's (added at its first report)
  std::size_t controller_first_ = 0;  // where the controller's begin
  bool controller_reported_ = false;
};

}  // namespace swarmbox
