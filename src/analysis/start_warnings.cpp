#include "swarmbox/analysis/start_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "swarmbox/analysis/spectral.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/state.hpp"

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

std::string consensus_dt_warning(double dt, double dt_bound) {
  std::ostringstream out;
  out << "dt = " << dt << " s exceeds the consensus stability bound " << dt_bound << " s (dt·k·λ_max < 2)";
  return out.str();
}

std::vector<std::string> setup_warnings(const World& world) {
  std::vector<std::string> warnings = start_warnings(world);
  const auto* consensus = std::get_if<ConsensusSpec>(&world.controller);
  // a big digraph's spectrum is dense, seconds at a few thousand robots, which `check` must not
  // spend (the run, which computes it anyway, still warns); an undirected one's is sparse
  constexpr std::size_t kMaxAnalyzedDigraph = 3000;
  if (consensus && world.network && (!world.network->directed || world.robots.size() <= kMaxAnalyzedDigraph)) {
    // what ConsensusMetrics predicts from when the run starts
    const State s0 = initial_state(world);
    std::vector<Vec2> p(s0.size());
    for (std::size_t i = 0; i < s0.size(); ++i) p[i] = s0.position(i);
    const GraphAnalysis g = analyze_network(*world.network, s0);
    const ConsensusPrediction c = predict_consensus(g, p, consensus->gain, world.time.dt);
    if (!c.stable) warnings.push_back(consensus_dt_warning(world.time.dt, c.dt_bound));
  }
  return warnings;
}

}  // namespace swarmbox
