#pragma once
// A uniform grid of square cells. Finding every pair closer than the cell size costs O(N) for
// bounded density, which is what lets collision checks and radius networks scale to 100,000
// robots. Cells are a dense array when the points' bounding box is compact (the common case: fast,
// no hashing), and a hash table otherwise, so memory follows the number of points and never the
// extent of the world.
#include <cstdint>
#include <span>
#include <vector>

namespace swarmbox {

class SpatialGrid {
 public:
  /// Bins the points (x[i], y[i]) into cells of side `cell` (> 0).
  void build(std::span<const double> x, std::span<const double> y, double cell);

  /// Calls f(i, j) once for every unordered pair i ≠ j in the same or adjacent cells: a superset
  /// of the pairs closer than the cell size. The caller measures the distance.
  template <class F>
  void for_each_candidate_pair(F&& f) const;

 private:
  struct Cell {
    std::int64_t cx, cy;
    std::uint32_t begin, end;  // range in order_
  };
  std::int64_t find(std::int64_t cx, std::int64_t cy) const;  // hashed mode: cell index or −1
  void build_dense(std::span<const double> x, std::span<const double> y);
  void build_hashed(std::span<const double> x, std::span<const double> y);

  double cell_ = 1.0;
  bool dense_ = false;
  // dense mode: an nx × ny array of cells in row order, origin at (x0_, y0_); cell k's points are
  // order_[start_[k] .. start_[k + 1])
  std::int64_t nx_ = 0, ny_ = 0;
  double x0_ = 0.0, y0_ = 0.0;
  std::vector<std::uint32_t> start_;
  std::vector<Cell> cells_;           // hashed mode: in order of first appearance (deterministic)
  std::vector<std::uint32_t> order_;  // point indices grouped by cell
  std::vector<std::int32_t> table_;   // hashed mode: open-addressing hash, cell index or −1
  std::uint64_t mask_ = 0;
  std::vector<std::int32_t> cell_of_;  // scratch: cell index of each point
  std::vector<std::uint32_t> fill_;    // scratch: dense counting sort
};

template <class F>
void SpatialGrid::for_each_candidate_pair(F&& f) const {
  // half of the 3×3 stencil, so that each pair of cells is visited once
  static constexpr int kForward[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  if (dense_) {
    // cells in row order; a cell's points are order_[start_[k] .. start_[k + 1])
    for (std::int64_t cy = 0; cy < ny_; ++cy)
      for (std::int64_t cx = 0; cx < nx_; ++cx) {
        const std::int64_t k = cy * nx_ + cx;
        const std::uint32_t begin = start_[static_cast<std::size_t>(k)], end = start_[static_cast<std::size_t>(k) + 1];
        if (begin == end) continue;
        for (std::uint32_t a = begin; a < end; ++a)
          for (std::uint32_t b = a + 1; b < end; ++b) f(order_[a], order_[b]);
        for (const auto& d : kForward) {
          const std::int64_t nx = cx + d[0], ny = cy + d[1];
          if (nx < 0 || nx >= nx_ || ny >= ny_) continue;
          const auto m = static_cast<std::size_t>(ny * nx_ + nx);
          for (std::uint32_t a = begin; a < end; ++a)
            for (std::uint32_t b = start_[m]; b < start_[m + 1]; ++b) f(order_[a], order_[b]);
        }
      }
    return;
  }
  for (const Cell& c : cells_) {
    if (c.begin == c.end) continue;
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

inline std::int64_t SpatialGrid::find(std::int64_t cx, std::int64_t cy) const {
  extern std::uint64_t spatial_grid_hash(std::int64_t cx, std::int64_t cy);
  for (std::uint64_t slot = spatial_grid_hash(cx, cy) & mask_;; slot = (slot + 1) & mask_) {
    const std::int32_t k = table_[slot];
    if (k < 0) return -1;
    const Cell& c = cells_[static_cast<std::size_t>(k)];
    if (c.cx == cx && c.cy == cy) return k;
  }
}

}  // namespace swarmbox
