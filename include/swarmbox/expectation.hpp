#pragma once
// Expectations: what a world says its run must show (`expect:` in a world file, docs/testing.md).
// `swarmbox test` runs every world that has them and reports which held; check_expectations
// (analysis/expectations.hpp) judges one run's result against them from C++ tests.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/vec2.hpp"

namespace swarmbox {

/// A bound on a number: at_most, at_least, or both.
struct Bound {
  std::optional<double> at_most, at_least;
};

/// One check of a run, as the world states it.
struct Expectation {
  enum class Kind {
    no_collision,   ///< no contact episode (`between`: robots, obstacles, or both)
    min_clearance,  ///< the smallest surface distance over the run ≥ `bound.at_least`
    reach_goal,     ///< every robot (or `robots`) within `tolerance` of the goal by `within`
    consensus,      ///< max_i ‖p_i − p̄‖ below `tolerance` by `within`
    flock,          ///< the network `connected` throughout; velocities `aligned` within `tolerance` by `within`
    metric,         ///< a metric's `statistic` (final, min, max, mean) within `bound`
  };
  Kind kind = Kind::no_collision;
  std::string name;  ///< how reports name it: "reach_goal", "metric formation_error final", ...
  std::string where;  ///< file:line:column of its entry, for messages
  // no_collision
  bool robots_with_robots = true, robots_with_obstacles = true, robots_with_walls = true;
  // reach_goal, consensus, flock.aligned
  double within = std::numeric_limits<double>::infinity();  ///< [s]; ∞: by the end of the run
  double tolerance = 0.0;                                    ///< [m] or [m/s]
  std::optional<Vec2> goal;                                  ///< reach_goal: unset, the world's goal
  std::vector<std::size_t> robots;                           ///< reach_goal: empty, every robot
  // flock
  bool connected = false, aligned = false;
  // metric (and min_clearance's at_least)
  std::string metric, statistic = "final";
  Bound bound;
};

/// A world's `expect:` block: its checks, and the seeds each must hold for.
struct ExpectSpec {
  std::vector<Expectation> checks;
  std::vector<std::uint64_t> seeds;  ///< empty: the world's own seed
};

/// What one check found in one run.
struct CheckResult {
  std::string name;
  bool passed = false;
  std::string message;  ///< what was measured against the bound, e.g. "robot 3 at 0.41 m from its goal at t = 20 s (tolerance 0.1)"
};

}  // namespace swarmbox
