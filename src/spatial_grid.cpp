#include "swarmbox/spatial_grid.hpp"

#include <algorithm>
#include <cmath>

namespace swarmbox {
namespace {

// Cell coordinates are clamped so that far-away points cannot overflow; clamped points only share
// cells (more candidates, never missed pairs).
constexpr double kCoordinateLimit = 1e15;

std::int64_t cell_coordinate(double v, double cell) {
  const double c = std::floor(v / cell);
  return static_cast<std::int64_t>(std::clamp(c, -kCoordinateLimit, kCoordinateLimit));
}

std::uint64_t hash_cell(std::int64_t cx, std::int64_t cy) {
  // splitmix64 finalizer over both coordinates
  std::uint64_t h = static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(cy);
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  h ^= h >> 31;
  return h;
}

}  // namespace

std::int64_t SpatialGrid::find(std::int64_t cx, std::int64_t cy) const {
  for (std::uint64_t slot = hash_cell(cx, cy) & mask_;; slot = (slot + 1) & mask_) {
    const std::int32_t k = table_[slot];
    if (k < 0) return -1;
    const Cell& c = cells_[static_cast<std::size_t>(k)];
    if (c.cx == cx && c.cy == cy) return k;
  }
}

void SpatialGrid::build(const std::vector<double>& x, const std::vector<double>& y, double cell) {
  cell_ = cell;
  const std::size_t n = x.size();
  std::size_t capacity = 16;
  while (capacity < 2 * n) capacity *= 2;
  table_.assign(capacity, -1);
  mask_ = capacity - 1;
  cells_.clear();
  cell_of_.resize(n);

  // assign each point its cell, creating cells in order of first appearance
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t cx = cell_coordinate(x[i], cell), cy = cell_coordinate(y[i], cell);
    std::uint64_t slot = hash_cell(cx, cy) & mask_;
    while (true) {
      const std::int32_t k = table_[slot];
      if (k < 0) {
        table_[slot] = static_cast<std::int32_t>(cells_.size());
        cell_of_[i] = table_[slot];
        cells_.push_back({cx, cy, 0, 0});
        break;
      }
      if (cells_[static_cast<std::size_t>(k)].cx == cx && cells_[static_cast<std::size_t>(k)].cy == cy) {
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
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    order_[cells_[static_cast<std::size_t>(cell_of_[i])].end++] = static_cast<std::uint32_t>(i);
}

}  // namespace swarmbox
