#pragma once
// One robot's candidates in a walk over a radius network's grid: the slots of the 3 × 3 cells
// around its own cell, as at most three ranges of consecutive slots of the cell order, ascending,
// the robot itself among them. Plain types only: the files built for wider vector units include it.
#include <cstdint>
#include <utility>

namespace swarmbox {

struct StencilRow {
  /// The entries a walk's forward buffer has beyond one per candidate (for writes without a branch).
  static constexpr std::uint32_t kSpare = 8;
  std::uint32_t slot = 0;  ///< the robot's slot in the cell order
  int count = 0;           ///< ranges[0 .. count): the candidates' slots, [first, second)
  std::pair<std::uint32_t, std::uint32_t> ranges[3] = {};
  /// Written by a row callback that knows it: the least ‖p_c − p_slot‖² over the forward neighbours
  /// it returns, from the walk's own coordinates (the points the network binned), so that the walk
  /// can pass over their contact check at once. Negative: not known (every edge is checked).
  mutable double nearest_d2 = -1.0;
};

/// The state in slot order of the cell order, for a walk's candidates to load several at once: each
/// array is followed by kSlotPadding readable entries.
struct SlotState {
  static constexpr std::uint32_t kSlotPadding = 8;
  const double *x = nullptr, *y = nullptr, *vx = nullptr, *vy = nullptr;
  double rho2 = 0.0;  ///< ρ²: a candidate j is robot i's neighbour when ‖p_j − p_i‖² < ρ² and j ≠ i
};

}  // namespace swarmbox
