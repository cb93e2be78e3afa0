#include "headings.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace swarmbox {

double wrap_angle(double angle) {
  constexpr double kPi = std::numbers::pi;
  const double wrapped = std::remainder(angle, 2 * kPi);  // in [−π, π]
  return wrapped <= -kPi ? wrapped + 2 * kPi : wrapped;
}

bool holds_heading_at_rest(const World& world) {
  if (std::holds_alternative<GoToPoseSpec>(world.controller)) return false;
  for (const GroupController& group : world.group_controllers)
    if (std::holds_alternative<GoToPoseSpec>(group.spec)) return false;
  return true;
}

double shown_end_heading(const Record& r, std::size_t robot, bool hold) {
  if (hold || !r.heading_series()) return r.end_heading(robot);
  return r.heading[r.at(r.samples() - 1, robot)];
}

std::vector<double> shown_headings(const Record& r, std::size_t robot, bool unwrap, bool hold) {
  if (!r.heading_series()) throw std::logic_error("this record keeps no heading series");
  std::vector<double> shown(r.samples());
  double held = 0.0;
  for (std::size_t k = 0; k < r.samples(); ++k) {
    const std::size_t at = r.at(k, robot);
    // at rest the heading stays what it was when the robot stopped (the first sample is its own)
    if (k == 0 || !hold || std::fabs(r.speed[at]) >= kRestSpeed) held = r.heading[at];
    shown[k] = unwrap ? held : wrap_angle(held);
  }
  return shown;
}

std::vector<std::vector<Vec2>> angle_pieces(const std::vector<double>& time, const std::vector<double>& angle) {
  constexpr double kPi = std::numbers::pi;
  std::vector<std::vector<Vec2>> pieces(1);
  for (std::size_t k = 0; k < angle.size(); ++k) {
    if (k > 0) {
      const double step = wrap_angle(angle[k] - angle[k - 1]);  // the turn between the samples
      if (std::fabs(angle[k] - angle[k - 1]) > kPi) {
        // it crossed ±π: end this piece at the edge it leaves by, start the next at the other edge
        const double edge = step > 0 ? kPi : -kPi;
        const double f = step != 0.0 ? (edge - angle[k - 1]) / step : 0.0;
        const double t = time[k - 1] + f * (time[k] - time[k - 1]);
        pieces.back().push_back({t, edge});
        pieces.push_back({{t, -edge}});
      }
    }
    pieces.back().push_back({time[k], angle[k]});
  }
  return pieces;
}

}  // namespace swarmbox
