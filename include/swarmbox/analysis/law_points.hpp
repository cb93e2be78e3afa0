#pragma once
// The points a law drives: with controller.mapping's projection, the points l ahead of the axles
// (the law moves those as single integrators, not the axles); otherwise the robots' positions.
// The analyses that judge a law (consensus, formation) measure these.
#include "swarmbox/control/unicycle_mapping.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

class LawPoints {
 public:
  explicit LawPoints(const World& world) : ahead_(world.mapping ? world.mapping->offset() : 0.0) {}
  /// how far ahead of the axles the points are [m]; 0: the positions themselves
  double ahead() const { return ahead_; }
  /// `s` with its positions replaced by the law's points (`s` itself when they are its positions)
  const State& of(const State& s) {
    if (ahead_ == 0.0) return s;
    points_ = s;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Vec2 q = projected_point(s.position(i), s.heading[i], ahead_);
      points_.x[i] = q.x;
      points_.y[i] = q.y;
    }
    return points_;
  }

 private:
  double ahead_;
  State points_;
};

}  // namespace swarmbox
