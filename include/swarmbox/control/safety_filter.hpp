#pragma once
// The world's `safety:` filter between whatever computed the controls and the robots: the barrier
// certificate (barrier.hpp) on single integrators directly and on kinematic unicycles through the
// point l ahead of the axle (unicycle_mapping.hpp), and what it did over the run.
#include <cstdint>
#include <optional>
#include <vector>

#include "swarmbox/control/barrier.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// What the filter did over a run (summary.json's `safety`).
struct SafetyReport {
  BarrierSpec spec;
  double cutoff = 0.0;                  ///< pairs farther apart got no constraint [m]
  std::int64_t steps = 0;               ///< steps filtered
  std::int64_t steps_changed = 0;       ///< steps at which it changed some robot's input
  std::int64_t robot_steps_changed = 0; ///< (robot, step) inputs it changed
  double max_change = 0.0;              ///< largest ‖u − û‖ of a (projected) velocity [m/s]
  std::int64_t max_change_step = -1;
  std::size_t max_change_robot = 0;
  double total_change = 0.0;            ///< Σ ‖u − û‖ over the changed inputs, for the mean
  std::int64_t infeasible = 0;          ///< (robot, step) QPs with no solution
  std::optional<std::int64_t> first_infeasible_step;
  std::size_t first_infeasible_robot = 0;
};

class SafetyFilter {
 public:
  explicit SafetyFilter(const World& world);
  /// `out` = the filtered `nominal` inputs (the robots' own) for state s.
  void apply(const State& s, const Controls& nominal, Controls& out);
  /// Filters a mapped law's single-integrator velocities in place, at the points it sees
  /// (controller.mapping): before the map, as Robotarium's examples do.
  void apply_to_law(const State& law_state, Controls& law_u);
  const SafetyReport& report() const { return report_; }

 private:
  void record(std::int64_t step);  // the step's outcomes_ into the report
  const World& world_;
  BarrierCertificate law_barrier_, native_barrier_;
  std::vector<double> qx_, qy_;
  std::vector<Vec2> u_;
  std::vector<BarrierOutcome> outcomes_;
  SafetyReport report_;
};

/// A change smaller than this is rounding, not the filter acting [m/s].
constexpr double kSafetyChangeTolerance = 1e-9;

}  // namespace swarmbox
