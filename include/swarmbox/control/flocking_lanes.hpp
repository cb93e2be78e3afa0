#pragma once
// A robot's flocking sum over its grid candidates in vector lanes: its candidates are consecutive
// slots of the cell order, so eight of them load at once from the state copied in that order, and
// those beyond ρ are masked out — no neighbour lists at all. Each of the eight lanes sums its own
// candidates in order, and the eight partial sums are added in one fixed tree (lane_total), so a
// robot's sum has the same bits on AVX-512, on AVX2 and one candidate at a time
// (control/flocking.cpp), whatever the number of threads. Built for AVX-512 and for AVX2 in files
// of their own (src/control/lanes/), chosen at run time by what the processor has. Plain types
// only: those files include it.
#include <cstdint>

#include "swarmbox/sim/stencil_row.hpp"

namespace swarmbox {

struct FlockingSpec;

/// The flocking law's gains, with its separation a whole power s(d) = d/‖d‖^exponent.
struct FlockingLaneLaw {
  double alpha = 0.0, beta = 0.0, gamma = 0.0;
  int exponent = 3;  ///< 1 to 4
};

/// The candidates a robot's sum handles at once: lane l takes the candidates l, l + 8, ... of each
/// of its candidate ranges.
constexpr std::uint32_t kLaneGroup = 8;
static_assert(kLaneGroup <= SlotState::kSlotPadding, "a group's loads stay inside the padded arrays");

/// The robot's eight lane sums added up, in the one order every path uses.
inline double lane_total(const double* s) { return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7])); }

/// The law's sum for the robot at candidates.slot into ax, ay; writes its neighbours at higher
/// slots to forward (room for every candidate and StencilRow::kSpare more) and returns their number,
/// and sets candidates.nearest_d2 from the state it read (+∞ with none).
using FlockingRowSum = std::uint32_t (*)(const FlockingLaneLaw& law, const SlotState& state,
                                         const StencilRow& candidates, double& ax, double& ay, std::uint32_t* forward);

/// The widest sum this processor runs for that law, or nullptr (no vector unit built for, or
/// SWARMBOX_LANES=off in the environment; SWARMBOX_LANES=avx2 stops at AVX2).
FlockingRowSum flocking_row_sum(const FlockingLaneLaw& law);

/// A flocking law's lanes: sum is nullptr where they do not cover the law (a separation other than
/// a whole power) or the processor.
struct FlockingLanes {
  FlockingLaneLaw law;
  FlockingRowSum sum = nullptr;
  static FlockingLanes for_law(const FlockingSpec& spec);
};

}  // namespace swarmbox
