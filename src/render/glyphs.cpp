#include "swarmbox/render/glyphs.hpp"

#include <algorithm>
#include <cmath>

namespace swarmbox {

void draw_meeting_point(DrawList& list, Vec2 p) {
  const Vec2 n{0, -9}, e{9, 0}, s{0, 9}, w{-9, 0};
  list.polyline({p + n, p + e, p + s, p + w, p + n}, 2.5, colors::meeting);
  list.disc(p, 2.5, colors::meeting);
}

double robot_glyph_size(double radius_px) {
  return std::max(radius_px, 6.0);
}

void draw_robot(DrawList& list, Model model, Vec2 p, double size, double theta, Color color, bool filled) {
  const double angle = -theta;  // screen y points down
  if (has_heading(model)) {
    const double s = 1.5 * size;
    if (filled) {
      list.oriented_triangle(p, s, angle, color);
      return;
    }
    const Vec2 f{std::cos(angle), std::sin(angle)}, n{-f.y, f.x};
    const Vec2 a = p + s * f, b = p - 0.6 * s * f + 0.55 * s * n, c = p - 0.6 * s * f - 0.55 * s * n;
    list.polyline({a, b, c, a}, 2.0, color);
    return;
  }
  if (filled)
    list.disc(p, size, color);
  else
    list.circle(p, size, 2.0, color);
}

void draw_obstacle(DrawList& list, Vec2 p, double radius, bool point) {
  if (point) {
    constexpr double kArm = 6.0;
    list.line(p - Vec2{kArm, kArm}, p + Vec2{kArm, kArm}, 2.5, colors::black);
    list.line(p - Vec2{kArm, -kArm}, p + Vec2{kArm, -kArm}, 2.5, colors::black);
    return;
  }
  list.disc(p, radius, colors::obstacle);
  list.circle(p, radius, 1.5, mix(colors::obstacle, colors::black, 0.4));
}

void draw_wall(DrawList& list, Vec2 a, Vec2 b) {
  list.line(a, b, 3.0, mix(colors::obstacle, colors::black, 0.4));
}

void draw_robot_goal(DrawList& list, Vec2 p) {
  list.line(p - Vec2{5, 5}, p + Vec2{5, 5}, 2.0, colors::goal);
  list.line(p - Vec2{5, -5}, p + Vec2{5, -5}, 2.0, colors::goal);
}

void draw_goal(DrawList& list, Vec2 p) {
  list.circle(p, 8.0, 2.5, colors::goal);
  list.line(p - Vec2{12, 0}, p + Vec2{12, 0}, 2.0, colors::goal);
  list.line(p - Vec2{0, 12}, p + Vec2{0, 12}, 2.0, colors::goal);
}

}  // namespace swarmbox
