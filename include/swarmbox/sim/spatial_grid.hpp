#pragma once
// A uniform grid of square cells. Finding every pair closer than the cell size costs O(N) for
// bounded density, which is what lets collision checks and radius networks scale to 100,000
// robots. Cells are a dense array when the points' bounding box is compact (the common case: fast,
// no hashing) or when it is compact but for a few far-flung points (binned at its border), and a
// hash table otherwise, so memory follows the number of points and never the extent of the world.
#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "swarmbox/sim/huge_pages.hpp"
#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {

class SpatialGrid {
 public:
  /// Bins the points (x[i], y[i]) into cells of side `cell` (> 0).
  void build(std::span<const double> x, std::span<const double> y, double cell);
  /// Bins the points for the pairs closer than `within` (> 0): cells of at least that size, larger
  /// (up to 4×) where the points spread wide, so that a sparse swarm's cells are not mostly empty.
  void build_within(std::span<const double> x, std::span<const double> y, double within);

  /// Calls f(i, j) once for every unordered pair i ≠ j in the same or adjacent cells (the half
  /// stencil: each pair of cells once): a superset of the pairs closer than the cell size. The
  /// caller measures the distance.
  template <class F>
  void for_each_candidate_pair(F&& f) const;

  /// Calls f(part, i, j, dx, dy, d²) once for every unordered pair closer than `within` (≤ the
  /// cell size), with (dx, dy) = p_j − p_i, reading the grid's own cell-ordered copy of the
  /// coordinates (the points' own order may be random in space). The cells are cut into `parts`
  /// consecutive ranges visited on parallel workers: f must only touch what belongs to its part.
  /// Concatenating per-part results in part order gives the order of a serial pass, whatever the
  /// number of parts.
  template <class F>
  void for_each_close_pair(double within, std::size_t parts, F&& f) const;

  /// The lower level under for_each_close_pair, for loops that want no branch per pair: calls
  /// g(part, a, first, last) so that the candidate pairs are (a, b) for b in [first, last), each
  /// unordered pair once, where a and b are slots of the cell order: point order()[a] at
  /// (sorted_x()[a], sorted_y()[a]). In a dense grid a cell row's cells are consecutive slots, so
  /// a point's candidates are two ranges (the rest of its row, the row above).
  template <class G>
  void for_each_candidate_range(std::size_t parts, G&& g) const;
  /// Every slot pair (a, b) closer than `within` (≤ the cell size) into parts[p] for the cells of
  /// part p (parts.size() parts, each cleared first): what the neighbour and pair searches share.
  void close_slot_pairs(double within,
                        std::vector<PerWorker<std::vector<std::pair<std::uint32_t, std::uint32_t>>>>& parts) const;
  /// Dense grids only (dense()): calls g(part, a, ranges, count) for every slot a, where
  /// ranges[0 .. count) are the slot ranges of the 3 × 3 cells around a's cell, in ascending slot
  /// order, a itself among them: each point's whole neighbourhood, so every unordered pair is seen
  /// from both ends. The cells are cut into parts as in for_each_candidate_range; part p holds the
  /// slots part_slots(p, parts), visited in ascending order.
  template <class G>
  void for_each_stencil(std::size_t parts, G&& g) const;
  std::pair<std::uint32_t, std::uint32_t> part_slots(std::size_t part, std::size_t parts) const;
  /// The cells [first, last) of part `part` of `parts`: consecutive, in order, about as many points each.
  std::pair<std::size_t, std::size_t> part_cells(std::size_t part, std::size_t parts) const;
  /// How many parts the cells are cut into when `parts` are asked for (never more than the cells).
  std::size_t part_count(std::size_t parts) const { return std::max<std::size_t>(1, std::min(parts, cell_count())); }
  /// The cells are a dense array (a compact bounding box): the layout for_each_stencil needs.
  bool dense() const { return dense_; }
  std::span<const std::uint32_t> order() const { return order_; }
  std::span<const double> sorted_x() const { return std::span<const double>(px_).first(order_.size()); }
  std::span<const double> sorted_y() const { return std::span<const double>(py_).first(order_.size()); }
  /// sorted_x() and sorted_y() are each followed by this many readable zeros (vector loads past
  /// the last point, masked out, as a walk's slot state needs).
  static constexpr std::size_t kCoordinatePadding = 8;

 private:
  struct Cell {
    std::int64_t cx, cy;
    std::uint32_t begin, end;  // range in order_
  };
  struct Box {
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  };
  static Box bounding_box(std::span<const double> x, std::span<const double> y);
  // the box of all but at most `spare` points beyond each side (the outermost on each axis)
  static Box core_box(std::span<const double> x, std::span<const double> y, Box box, double cell, std::size_t spare);
  void bin(std::span<const double> x, std::span<const double> y, double cell, const Box& box);
  std::int64_t find(std::int64_t cx, std::int64_t cy) const;  // hashed mode: cell index or −1
  std::size_t cell_count() const { return dense_ ? static_cast<std::size_t>(nx_ * ny_) : cells_.size(); }
  // the points of cell k (dense: k in row order; hashed: cells_[k]) as a range of order_
  std::pair<std::uint32_t, std::uint32_t> points_of(std::size_t k) const;
  // hashed mode: calls g(m) for every cell m after cell k in the half stencil that holds points
  template <class G>
  void for_each_forward_cell(std::size_t k, G&& g) const;
  void build_dense(std::span<const double> x, std::span<const double> y);
  void build_hashed(std::span<const double> x, std::span<const double> y);
  void copy_coordinates(std::span<const double> x, std::span<const double> y);

  double cell_ = 1.0;
  bool dense_ = false;
  // dense mode: an nx × ny array of cells in row order, origin at (x0_, y0_); cell k's points are
  // order_[start_[k] .. start_[k + 1])
  std::int64_t nx_ = 0, ny_ = 0;
  double x0_ = 0.0, y0_ = 0.0;
  std::vector<std::uint32_t> start_;
  std::vector<Cell> cells_;           // hashed mode: in order of first appearance (deterministic)
  // (the per-point arrays in scratch memory: see allocate_scratch)
  ScratchVector<std::uint32_t> order_;  // point indices grouped by cell
  ScratchVector<double> px_, py_;       // the points' coordinates in the order of order_
  std::vector<std::int32_t> table_;   // hashed mode: open-addressing hash, cell index or −1
  std::uint64_t mask_ = 0;
  ScratchVector<std::int32_t> cell_of_;  // scratch: cell index of each point
  std::vector<std::uint32_t> fill_;    // scratch: dense counting sort
};

template <class F>
void SpatialGrid::for_each_candidate_pair(F&& f) const {
  for_each_candidate_range(1, [&](std::size_t, std::uint32_t a, std::uint32_t first, std::uint32_t last) {
    for (std::uint32_t b = first; b < last; ++b) f(order_[a], order_[b]);
  });
}

inline std::pair<std::uint32_t, std::uint32_t> SpatialGrid::points_of(std::size_t k) const {
  if (dense_) return {start_[k], start_[k + 1]};
  return {cells_[k].begin, cells_[k].end};
}

template <class G>
void SpatialGrid::for_each_forward_cell(std::size_t k, G&& g) const {
  static constexpr int kForward[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  const Cell& c = cells_[k];
  for (const auto& d : kForward) {
    const std::int64_t m = find(c.cx + d[0], c.cy + d[1]);
    if (m >= 0) g(static_cast<std::size_t>(m));
  }
}

template <class G>
void SpatialGrid::for_each_candidate_range(std::size_t parts, G&& g) const {
  parts = part_count(parts);
  auto visit = [&](std::size_t part) {
    const auto [first, last] = part_cells(part, parts);
    for (std::size_t k = first; k < last; ++k) {
      const std::uint32_t begin = points_of(k).first, end = points_of(k).second;  // (clang 14 cannot capture bindings)
      if (begin == end) continue;
      if (dense_) {
        // this row: the rest of this cell and the next one; the row above: three cells
        const std::int64_t cx = static_cast<std::int64_t>(k) % nx_, cy = static_cast<std::int64_t>(k) / nx_;
        const std::uint32_t row_end = start_[k + (cx + 1 < nx_ ? 2 : 1)];
        std::uint32_t above_begin = 0, above_end = 0;
        if (cy + 1 < ny_) {
          const std::size_t up = k + static_cast<std::size_t>(nx_);
          above_begin = start_[up - (cx > 0 ? 1 : 0)];
          above_end = start_[up + (cx + 1 < nx_ ? 2 : 1)];
        }
        for (std::uint32_t a = begin; a < end; ++a) {
          g(part, a, a + 1, row_end);
          if (above_begin < above_end) g(part, a, above_begin, above_end);
        }
        continue;
      }
      for (std::uint32_t a = begin; a < end; ++a) g(part, a, a + 1, end);
      for_each_forward_cell(k, [&](std::size_t m) {
        const auto [mb, me] = points_of(m);
        for (std::uint32_t a = begin; a < end; ++a) g(part, a, mb, me);
      });
    }
  };
  if (parts == 1)
    visit(0);
  else
    run_chunks(parts, visit);
}

template <class G>
void SpatialGrid::for_each_stencil(std::size_t parts, G&& g) const {
  parts = part_count(parts);
  auto visit = [&](std::size_t part) {
    const auto [first, last] = part_cells(part, parts);
    for (std::size_t k = first; k < last; ++k) {
      if (start_[k] == start_[k + 1]) continue;
      // a row's three cells are consecutive slots: one range for the row below, this row, above
      const std::int64_t cx = static_cast<std::int64_t>(k) % nx_, cy = static_cast<std::int64_t>(k) / nx_;
      const std::size_t left = cx > 0 ? 1 : 0, right = cx + 1 < nx_ ? 2 : 1;
      const auto row = static_cast<std::size_t>(nx_);
      std::pair<std::uint32_t, std::uint32_t> ranges[3];
      int count = 0;
      if (cy > 0) ranges[count++] = {start_[k - row - left], start_[k - row + right]};
      ranges[count++] = {start_[k - left], start_[k + right]};
      if (cy + 1 < ny_) ranges[count++] = {start_[k + row - left], start_[k + row + right]};
      for (std::uint32_t a = start_[k]; a < start_[k + 1]; ++a) g(part, a, ranges, count);
    }
  };
  if (parts == 1)
    visit(0);
  else
    run_chunks(parts, visit);
}

inline std::pair<std::uint32_t, std::uint32_t> SpatialGrid::part_slots(std::size_t part, std::size_t parts) const {
  const auto [first, last] = part_cells(part, parts);
  return {start_[first], start_[last]};  // dense grids: cell k's slots are start_[k] .. start_[k + 1]
}

inline std::pair<std::size_t, std::size_t> SpatialGrid::part_cells(std::size_t part, std::size_t parts) const {
  // cut where the points are split evenly, not the cells: a swarm that fills part of its box (a
  // flock gathered on one side, far-flung robots) would otherwise leave a worker idle
  const std::size_t cells = cell_count(), n = order_.size();
  parts = part_count(parts);
  const auto cut = [&](std::size_t p) -> std::size_t {
    if (p == 0) return 0;
    if (p == parts) return cells;
    const std::size_t slot = n * p / parts;  // the first cell starting at or after it
    std::size_t lo = 0, hi = cells;
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (points_of(mid).first < slot) lo = mid + 1; else hi = mid;
    }
    return lo;
  };
  return {cut(part), cut(part + 1)};
}

template <class F>
void SpatialGrid::for_each_close_pair(double within, std::size_t parts, F&& f) const {
  const double within2 = within * within;
  for_each_candidate_range(parts, [&](std::size_t part, std::uint32_t a, std::uint32_t first, std::uint32_t last) {
    const double xa = px_[a], ya = py_[a];
    for (std::uint32_t b = first; b < last; ++b) {
      const double dx = px_[b] - xa, dy = py_[b] - ya, d2 = dx * dx + dy * dy;
      if (d2 < within2) f(part, order_[a], order_[b], dx, dy, d2);
    }
  });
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
