#include "swarmbox/sim/obstacle_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarmbox {
namespace {

// cells in all: beyond this the cells grow, so memory follows the obstacles, not the world's extent
constexpr double kMaxCells = 1 << 22;

}  // namespace

ObstacleGrid::ObstacleGrid(const std::vector<Obstacle>& obstacles, double reach) {
  if (!(reach > 0.0) || !std::isfinite(reach))
    throw std::invalid_argument("obstacle grid reach must be finite and > 0");
  if (obstacles.empty()) return;
  // the box every grown disc lies in; a point outside it is near no obstacle
  double x1 = -INFINITY, y1 = -INFINITY, max_radius = 0.0;
  x0_ = y0_ = INFINITY;
  for (const Obstacle& o : obstacles) {
    const double grown = o.radius + reach;
    x0_ = std::min(x0_, o.center.x - grown), y0_ = std::min(y0_, o.center.y - grown);
    x1 = std::max(x1, o.center.x + grown), y1 = std::max(y1, o.center.y + grown);
    max_radius = std::max(max_radius, o.radius);
  }
  // cells about the size of a grown disc, so each obstacle lands in a few cells
  cell_ = std::max(reach + max_radius, std::sqrt((x1 - x0_) * (y1 - y0_) / kMaxCells));
  nx_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((x1 - x0_) / cell_)));
  ny_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((y1 - y0_) / cell_)));
  // counting sort of (cell, obstacle): every cell the grown disc's bounding box covers
  auto cells_of = [&](const Obstacle& o, auto&& visit) {
    const double grown = o.radius + reach;
    const auto lo_x =
        std::clamp<std::int64_t>(static_cast<std::int64_t>((o.center.x - grown - x0_) / cell_), 0, nx_ - 1);
    const auto hi_x =
        std::clamp<std::int64_t>(static_cast<std::int64_t>((o.center.x + grown - x0_) / cell_), 0, nx_ - 1);
    const auto lo_y =
        std::clamp<std::int64_t>(static_cast<std::int64_t>((o.center.y - grown - y0_) / cell_), 0, ny_ - 1);
    const auto hi_y =
        std::clamp<std::int64_t>(static_cast<std::int64_t>((o.center.y + grown - y0_) / cell_), 0, ny_ - 1);
    for (std::int64_t cy = lo_y; cy <= hi_y; ++cy)
      for (std::int64_t cx = lo_x; cx <= hi_x; ++cx) visit(static_cast<std::size_t>(cy * nx_ + cx));
  };
  start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  for (const Obstacle& o : obstacles) cells_of(o, [&](std::size_t k) { ++start_[k + 1]; });
  for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
  index_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::uint32_t j = 0; j < obstacles.size(); ++j)
    cells_of(obstacles[j], [&](std::size_t k) { index_[fill[k]++] = j; });
}

}  // namespace swarmbox
