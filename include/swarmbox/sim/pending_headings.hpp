#pragma once
// Integrators' headings, worked out only where someone reads them (issue 25). A single or double
// integrator's heading is the direction of its last non-zero velocity, atan2(v_y, v_x): taken at
// every step it cost as much as the rest of the Euler step, while most steps nobody reads it (the
// built-in laws do not, the trajectory is thinned, the figures sampled). set_velocity() notes the
// velocity here instead, and settle() turns what was noted into headings: the same bits as an
// atan2 at every step, since only the last velocity noted decides.
#include <cstddef>
#include <vector>

#include "swarmbox/state.hpp"
#include "swarmbox/vec2.hpp"

namespace swarmbox {

class PendingHeadings {
 public:
  explicit PendingHeadings(std::size_t robots = 0) : x_(robots, 0.0), y_(robots, 0.0) {}
  /// Robot i moves with v ≠ 0 now: its heading is atan2(v) once settled. Robots are noted from
  /// parallel workers, each its own.
  void note(std::size_t i, Vec2 v) {
    x_[i] = v.x;
    y_[i] = v.y;
  }
  /// note() for each robot in [first, last) whose velocity (vx[i], vy[i]) is not (0, 0), in one
  /// loop without branches.
  void note_moving(std::size_t first, std::size_t last, const double* vx, const double* vy) {
    for (std::size_t i = first; i < last; ++i) {
      const bool moving = vx[i] != 0.0 || vy[i] != 0.0;
      x_[i] = moving ? vx[i] : x_[i];
      y_[i] = moving ? vy[i] : y_[i];
    }
  }
  /// Each robot noted since the last settle gets the heading of the last velocity noted for it;
  /// the others keep theirs.
  void settle(State& s);

 private:
  std::vector<double> x_, y_;  // (0, 0): nothing noted (a noted velocity is never (0, 0))
};

}  // namespace swarmbox
