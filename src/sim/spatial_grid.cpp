#include "swarmbox/sim/spatial_grid.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {
namespace {

// Cell coordinates are clamped so that far-away points cannot overflow; clamped points only share
// cells (more candidates, never missed pairs).
constexpr double kCoordinateLimit = 1e15;

std::int64_t cell_coordinate(double v, double cell) {
  const double c = std::floor(v / cell);
  return static_cast<std::int64_t>(std::clamp(c, -kCoordinateLimit, kCoordinateLimit));
}

// A dense array is used while it has at most this many cells per point.
constexpr std::int64_t kDenseCellsPerPoint = 16;

// A few robots flung far (a crowd's overlaps at the start make the separation term huge: at
// 100,000 uniform starts four of them fly off at 100 m/s) would grow the box, and with it the cells
// every step visits, until the grid turned into a hash and the walks over it were lost. Above
// kTrimAbove cells per point, the dense cells cover the box of all but the outermost points
// instead: at most one in kTrimFrom beyond each side, and only where that halves the cells. Those
// points are binned into the border cells (a cell index is clamped into the array, which keeps it
// monotone: points closer than a cell stay in the same or neighbouring cells, and every search
// measures true distances), so they only add candidates there.
constexpr double kTrimAbove = 2.0;
constexpr std::size_t kTrimFrom = 1024;
constexpr std::size_t kTrimBins = 4096;  // per axis and pass: 1/4096 of the box's width

double cells_of(double width, double height, double cell) {
  return (std::floor(width / cell) + 1) * (std::floor(height / cell) + 1);
}

// the bin of v among `bins` bins from lo, `scale` bins per unit (values outside in the end bins)
std::size_t bin_of(double v, double lo, double scale, std::size_t bins) {
  return static_cast<std::size_t>(std::clamp((v - lo) * scale, 0.0, static_cast<double>(bins - 1)));
}

// [lo, hi] narrowed past the end bins of h holding at most `spare` points in all, from each end
std::pair<double, double> narrowed(const std::vector<std::uint32_t>& h, double lo, double hi, std::size_t spare) {
  const double width = (hi - lo) / static_cast<double>(h.size());
  std::size_t first = 0, last = h.size() - 1, below = 0, above = 0;
  while (first < last && below + h[first] <= spare) below += h[first++];
  while (last > first && above + h[last] <= spare) above += h[last--];
  return {lo + static_cast<double>(first) * width, std::min(hi, lo + static_cast<double>(last + 1) * width)};
}

}  // namespace

std::uint64_t spatial_grid_hash(std::int64_t cx, std::int64_t cy) {
  // splitmix64 finalizer over both coordinates
  std::uint64_t h = static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(cy);
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  h ^= h >> 31;
  return h;
}

void SpatialGrid::build(std::span<const double> x, std::span<const double> y, double cell) {
  bin(x, y, cell, bounding_box(x, y));
}

void SpatialGrid::build_within(std::span<const double> x, std::span<const double> y, double within) {
  // about four cells per point where the points spread wide (each point's candidates stay about
  // one on uniform starts), never below `within` and at most four times it: in a crowd or a tight
  // cluster the cells stay at `within`, and far stragglers cannot make the cells huge
  const Box box = bounding_box(x, y);
  const double area = (box.xmax - box.xmin) * (box.ymax - box.ymin);
  const double spread = x.empty() ? 0.0 : std::sqrt(area / (4.0 * static_cast<double>(x.size())));
  // (a span overflowing to ∞ times a zero one is NaN: then the cells stay at `within`)
  bin(x, y, std::isfinite(spread) ? std::clamp(spread, within, 4.0 * within) : within, box);
}

SpatialGrid::Box SpatialGrid::bounding_box(std::span<const double> x, std::span<const double> y) {
  if (x.empty()) return {};
  // one pass without branches (two minmax_element passes, with branches, cost twice the grid's
  // build at 100,000 robots): the same box, the least and greatest being values, not positions
  Box b{x[0], x[0], y[0], y[0]};
  for (std::size_t i = 1; i < x.size(); ++i) {
    b.xmin = x[i] < b.xmin ? x[i] : b.xmin, b.xmax = x[i] > b.xmax ? x[i] : b.xmax;
    b.ymin = y[i] < b.ymin ? y[i] : b.ymin, b.ymax = y[i] > b.ymax ? y[i] : b.ymax;
  }
  return b;
}

void SpatialGrid::bin(std::span<const double> x, std::span<const double> y, double cell, const Box& box) {
  cell_ = cell;
  const std::size_t n = x.size();
  cell_of_.resize(n);
  order_.resize(n);
  if (n == 0) {
    dense_ = true;
    nx_ = ny_ = 0;
    start_.assign(1, 0);
    px_.clear();
    py_.clear();
    return;
  }
  Box dense = box;
  double cells = cells_of(box.xmax - box.xmin, box.ymax - box.ymin, cell);
  if (n >= kTrimFrom && std::isfinite(cells) && cells > kTrimAbove * static_cast<double>(n)) {
    const Box core = core_box(x, y, box, cell, n / kTrimFrom);
    const double core_cells = cells_of(core.xmax - core.xmin, core.ymax - core.ymin, cell);
    if (2.0 * core_cells <= cells) dense = core, cells = core_cells;
  }
  if (std::isfinite(cells) && cells <= static_cast<double>(kDenseCellsPerPoint * static_cast<std::int64_t>(n) + 64)) {
    x0_ = dense.xmin;
    y0_ = dense.ymin;
    nx_ = static_cast<std::int64_t>((dense.xmax - dense.xmin) / cell) + 1;
    ny_ = static_cast<std::int64_t>((dense.ymax - dense.ymin) / cell) + 1;
    build_dense(x, y);
  } else {
    build_hashed(x, y);
  }
}

SpatialGrid::Box SpatialGrid::core_box(std::span<const double> x, std::span<const double> y, Box box, double cell,
                                       std::size_t spare) {
  // a histogram of each axis narrows the box to its bins; another pass while a bin is wider than
  // a cell (points outside the box counted in its end bins, so `spare` bounds all passes together)
  std::vector<std::uint32_t> hx(kTrimBins), hy(kTrimBins);
  for (int pass = 0; pass < 4; ++pass) {
    const double width = box.xmax - box.xmin, height = box.ymax - box.ymin;
    const double bins = static_cast<double>(kTrimBins);
    const double sx = width > 0.0 ? bins / width : 0.0, sy = height > 0.0 ? bins / height : 0.0;
    std::fill(hx.begin(), hx.end(), 0u);
    std::fill(hy.begin(), hy.end(), 0u);
    for (std::size_t i = 0; i < x.size(); ++i) {
      ++hx[bin_of(x[i], box.xmin, sx, kTrimBins)];
      ++hy[bin_of(y[i], box.ymin, sy, kTrimBins)];
    }
    std::tie(box.xmin, box.xmax) = narrowed(hx, box.xmin, box.xmax, spare);
    std::tie(box.ymin, box.ymax) = narrowed(hy, box.ymin, box.ymax, spare);
    if (std::max(width, height) <= bins * cell) break;  // its bins were no wider than a cell
  }
  return box;
}

void SpatialGrid::copy_coordinates(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = order_.size();
  px_.resize(n + kCoordinatePadding);
  py_.resize(n + kCoordinatePadding);
  std::fill(px_.begin() + static_cast<std::ptrdiff_t>(n), px_.end(), 0.0);
  std::fill(py_.begin() + static_cast<std::ptrdiff_t>(n), py_.end(), 0.0);
  parallel_for(n, [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k) px_[k] = x[order_[k]], py_[k] = y[order_[k]];
  }, kParallelLightFrom);
}

void SpatialGrid::build_dense(std::span<const double> x, std::span<const double> y) {
  dense_ = true;
  const std::size_t n = x.size();
  const auto cells = static_cast<std::size_t>(nx_ * ny_);
  start_.assign(cells + 1, 0);
  const double inverse = 1.0 / cell_;
  // counting sort of the points by cell
  for (std::size_t i = 0; i < n; ++i) {
    // (clamped into the array: a box that leaves the outermost points out bins them at its border)
    const auto cx = static_cast<std::int64_t>(std::clamp((x[i] - x0_) * inverse, 0.0, static_cast<double>(nx_ - 1)));
    const auto cy = static_cast<std::int64_t>(std::clamp((y[i] - y0_) * inverse, 0.0, static_cast<double>(ny_ - 1)));
    cell_of_[i] = static_cast<std::int32_t>(cy * nx_ + cx);
    ++start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  }
  for (std::size_t k = 0; k < cells; ++k) start_[k + 1] += start_[k];
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    order_[fill_[static_cast<std::size_t>(cell_of_[i])]++] = static_cast<std::uint32_t>(i);
  copy_coordinates(x, y);
}

void SpatialGrid::build_hashed(std::span<const double> x, std::span<const double> y) {
  dense_ = false;
  const std::size_t n = x.size();
  std::size_t capacity = 16;
  while (capacity < 2 * n) capacity *= 2;
  table_.assign(capacity, -1);
  mask_ = capacity - 1;
  cells_.clear();

  // assign each point its cell, creating cells in order of first appearance
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t cx = cell_coordinate(x[i], cell_), cy = cell_coordinate(y[i], cell_);
    std::uint64_t slot = spatial_grid_hash(cx, cy) & mask_;
    while (true) {
      const std::int32_t k = table_[slot];
      if (k < 0) {
        table_[slot] = static_cast<std::int32_t>(cells_.size());
        cell_of_[i] = table_[slot];
        cells_.push_back({cx, cy, 0, 0});
        break;
      }
      const Cell& c = cells_[static_cast<std::size_t>(k)];
      if (c.cx == cx && c.cy == cy) {
        cell_of_[i] = k;
        break;
      }
      slot = (slot + 1) & mask_;
    }
    ++cells_[static_cast<std::size_t>(cell_of_[i])].end;  // count for now
  }

  // counting sort of the points by cell
  std::uint32_t offset = 0;
  for (Cell& c : cells_) {
    const std::uint32_t count = c.end;
    c.begin = c.end = offset;
    offset += count;
  }
  for (std::size_t i = 0; i < n; ++i)
    order_[cells_[static_cast<std::size_t>(cell_of_[i])].end++] = static_cast<std::uint32_t>(i);
  copy_coordinates(x, y);
}

void SpatialGrid::close_slot_pairs(
    double within, std::vector<PerWorker<std::vector<std::pair<std::uint32_t, std::uint32_t>>>>& parts) const {
  for (auto& part : parts) part.value.clear();
  const double within2 = within * within;
  for_each_candidate_range(parts.size(), [&](std::size_t part, std::uint32_t a, std::uint32_t first, std::uint32_t last) {
    // without a branch per pair (about a third are neighbours: a branch would mispredict often):
    // every candidate is written, and the end moves past the close ones
    auto& found = parts[part].value;
    std::size_t size = found.size();
    found.resize(size + (last - first));
    const double xa = px_[a], ya = py_[a];
    for (std::uint32_t b = first; b < last; ++b) {
      const double dx = px_[b] - xa, dy = py_[b] - ya;
      found[size] = {a, b};
      size += dx * dx + dy * dy < within2;
    }
    found.resize(size);
  });
}

}  // namespace swarmbox
