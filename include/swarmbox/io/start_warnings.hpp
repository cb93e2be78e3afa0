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

}  // namespace swarmbox
