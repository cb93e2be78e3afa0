#pragma once
// Every pair of robots closer than ρ, each pair once, as two index arrays: what a law written over
// pairs wants (a term per pair, added to one robot and subtracted from the other), and what
// Python's sim.pairs(rho) hands to numpy without a copy (the indices are numpy's own type).
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "swarmbox/sim/parallel.hpp"
#include "swarmbox/sim/spatial_grid.hpp"

namespace swarmbox {

/// Pair k is robots i[k] < j[k], ‖p_i − p_j‖ < ρ; distance[k] = ‖p_j − p_i‖ when asked for.
/// The order is the grid's (cell by cell): the same for the same positions, whatever the number
/// of threads, but not sorted.
struct NeighborPairs {
  std::vector<std::int64_t> i, j;
  std::vector<double> distance;  ///< empty unless asked for
  std::size_t size() const { return i.size(); }
};

/// Finds the pairs through the grid (O(N) for bounded density); keeps its scratch between calls.
class PairSearch {
 public:
  void find(std::span<const double> x, std::span<const double> y, double rho, NeighborPairs& out,
            bool distances = false);

 private:
  SpatialGrid grid_;
  std::vector<PerWorker<std::vector<std::pair<std::uint32_t, std::uint32_t>>>> parts_;  // slot pairs per part
};

}  // namespace swarmbox
