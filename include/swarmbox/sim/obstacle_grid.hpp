#pragma once
// Which obstacles are near a point, without testing every obstacle: the static obstacles are
// binned once into a uniform grid, each into every cell its disc, grown by the reach, overlaps. A
// query then reads one cell: O(1) per robot for bounded obstacle density, so 100,000 robots among
// 1,000 obstacles never pay for 10⁸ pairs.
#include <cstdint>
#include <vector>

#include "swarmbox/vec2.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

class ObstacleGrid {
 public:
  ObstacleGrid() = default;
  /// Indexes the obstacles for queries of everything whose perimeter is within `reach` (> 0).
  ObstacleGrid(const std::vector<Obstacle>& obstacles, double reach);

  /// Calls f(j) for a superset of the obstacles j whose perimeter is within the reach of p (each
  /// once, in ascending order); the caller measures the distance.
  template <class F>
  void for_each_near(Vec2 p, F&& f) const;

 private:
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_, index_;  // cell k's obstacles: index_[start_[k] .. start_[k + 1])
};

template <class F>
void ObstacleGrid::for_each_near(Vec2 p, F&& f) const {
  if (nx_ == 0) return;
  const double fx = (p.x - x0_) / cell_, fy = (p.y - y0_) / cell_;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < static_cast<double>(nx_) && fy < static_cast<double>(ny_))) return;
  const auto k = static_cast<std::size_t>(static_cast<std::int64_t>(fy) * nx_ + static_cast<std::int64_t>(fx));
  for (std::uint32_t e = start_[k]; e < start_[k + 1]; ++e) f(index_[e]);
}

}  // namespace swarmbox
