#pragma once
// A uniform grid of square cells, hashed so that memory follows the number of points and not the
// extent of the world. Finding every pair closer than the cell size costs O(N) for bounded density,
// which is what lets collision checks and radius networks scale to 100,000 robots.
#include <cstdint>
#include <vector>

namespace swarmbox {

class SpatialGrid {
 public:
  /// Bins the points (x[i], y[i]) into cells of side `cell` (> 0).
  void build(const std::vector<double>& x, const std::vector<double>& y, double cell);

  /// Calls f(i, j) once for every unordered pair i ≠ j in the same or adjacent cells: a superset
  /// of the pairs closer than the cell size. The caller measures the distance.
  template <class F>
  void for_each_candidate_pair(F&& f) const;

  double cell_size() const { return cell_; }

 private:
  struct Cell {
    std::int64_t cx, cy;
    std::uint32_t begin, end;  // range in order_
  };
  std::int64_t find(std::int64_t cx, std::int64_t cy) const;  // cell index or −1

  double cell_ = 1.0;
  std::vector<Cell> cells_;           // in order of first appearance (deterministic)
  std::vector<std::uint32_t> order_;  // point indices grouped by cell
  std::vector<std::int32_t> table_;   // open-addressing hash: cell index or −1
  std::uint64_t mask_ = 0;
  std::vector<std::int32_t> cell_of_;  // scratch: cell index of each point
};

template <class F>
void SpatialGrid::for_each_candidate_pair(F&& f) const {
  // half of the 3×3 stencil, so that each pair of cells is visited once
  static constexpr int kForward[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  for (const Cell& c : cells_) {
    for (std::uint32_t a = c.begin; a < c.end; ++a)
      for (std::uint32_t b = a + 1; b < c.end; ++b) f(order_[a], order_[b]);
    for (const auto& d : kForward) {
      const std::int64_t k = find(c.cx + d[0], c.cy + d[1]);
      if (k < 0) continue;
      const Cell& n = cells_[static_cast<std::size_t>(k)];
      for (std::uint32_t a = c.begin; a < c.end; ++a)
        for (std::uint32_t b = n.begin; b < n.end; ++b) f(order_[a], order_[b]);
    }
  }
}

}  // namespace swarmbox
