#pragma once
// Warnings about a world that can be told before it runs, printed by both `check` and `run`.
#include <string>
#include <vector>

#include "swarmbox/world.hpp"

namespace swarmbox {

/// Circles in the plane cover at most π/(2√3) of it (the hexagonal packing).
inline constexpr double kDensestPacking = 0.9069;

/// A robot group's packing fraction: its bodies' area over the box its initial positions span
/// (grown by its largest radius). Above kDensestPacking the bodies cannot all fit.
struct GroupPacking {
  int group = 0;
  std::size_t robots = 0;
  double width = 0.0, height = 0.0, fraction = 0.0;
};
std::vector<GroupPacking> group_packing(const World& world);

/// Everything worth a warning before the run: over-packed groups (with their packing fraction).
std::vector<std::string> start_warnings(const World& world);

/// The warning of a consensus run whose dt passes the stability bound 2 / (k·max Re λ).
std::string consensus_dt_warning(double dt, double dt_bound);

/// Every warning `run` gives that the world alone tells, as `check` prints them: start_warnings(),
/// then, for consensus, the stability bound from the network at t = 0 (the graph the run predicts
/// from), word for word as the run ends with it.
std::vector<std::string> setup_warnings(const World& world);

}  // namespace swarmbox
