#include "swarmbox/io/start_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace swarmbox {

std::vector<GroupPacking> group_packing(const World& world) {
  struct Extent {
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    double area = 0.0, radius = 0.0;
    std::size_t robots = 0;
  };
  std::vector<Extent> extents;
  for (const Robot& r : world.robots) {
    if (static_cast<std::size_t>(r.group) >= extents.size()) extents.resize(static_cast<std::size_t>(r.group) + 1);
    Extent& e = extents[static_cast<std::size_t>(r.group)];
    const Vec2 p = r.init.position;
    e.xmin = std::min(e.xmin, p.x), e.xmax = std::max(e.xmax, p.x);
    e.ymin = std::min(e.ymin, p.y), e.ymax = std::max(e.ymax, p.y);
    e.area += std::numbers::pi * r.radius * r.radius;
    e.radius = std::max(e.radius, r.radius);
    ++e.robots;
  }
  std::vector<GroupPacking> packing;
  for (std::size_t g = 0; g < extents.size(); ++g) {
    const Extent& e = extents[g];
    if (e.robots == 0) continue;
    const double w = e.xmax - e.xmin + 2.0 * e.radius, h = e.ymax - e.ymin + 2.0 * e.radius;
    packing.push_back({static_cast<int>(g), e.robots, w, h, w * h > 0.0 ? e.area / (w * h) : 0.0});
  }
  return packing;
}

std::vector<std::string> start_warnings(const World& world) {
  std::vector<std::string> warnings;
  for (const GroupPacking& p : group_packing(world)) {
    if (p.robots < 2 || p.fraction <= kDensestPacking) continue;
    std::ostringstream w;
    w.precision(3);
    w << "robots[" << p.group << "]: " << p.robots << " bodies cover " << p.fraction << "× the " << p.width << " × "
      << p.height << " m they start in (packing fraction " << p.fraction << "; circles fit up to " << kDensestPacking
      << "): they overlap from the start, "
      << (world.physics == Physics::box2d ? "and Box2D will push them apart hard"
                                          : "and pass through each other (physics: euler)")
      << "; widen the start region or lower count or radius";
    warnings.push_back(w.str());
  }
  return warnings;
}

}  // namespace swarmbox
