#pragma once
// The shapes made of others — an arrow (a shaft and a triangular head), a polyline's round joins,
// an oriented triangle — with their geometry in one place, so the OpenGL draw list and the CPU
// splat layer draw the same pictures.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "swarmbox/vec2.hpp"

namespace swarmbox {

struct ArrowPieces {
  Vec2 shaft_end;         ///< the shaft runs from `from` to here (a little into the head)
  Vec2 tip, left, right;  ///< the head
};

/// An arrow from `from` to `to` with a head `head` long (at most the arrow); none when from == to.
inline std::optional<ArrowPieces> arrow_pieces(Vec2 from, Vec2 to, double head) {
  const Vec2 d = to - from;
  const double length = norm(d);
  if (length == 0.0) return std::nullopt;
  const Vec2 u = (1.0 / length) * d, n{-u.y, u.x};
  head = std::min(head, length);
  const Vec2 base = to - head * u;
  return ArrowPieces{base + 0.2 * head * u, to, base + 0.45 * head * n, base - 0.45 * head * n};
}

/// A polyline as its segments, and (for lines of 2 px and more) round joins that fill the wedges
/// between segments meeting at an angle: segment(a, b), join(centre, radius, ring width).
template <class Segment, class Join>
void polyline_pieces(const std::vector<Vec2>& points, double width, Segment&& segment, Join&& join) {
  for (std::size_t i = 1; i < points.size(); ++i) segment(points[i - 1], points[i]);
  if (width >= 2.0)
    for (std::size_t i = 1; i + 1 < points.size(); ++i) join(points[i], width / 4, width / 2);
}

/// The three corners of a triangle pointing along `angle` (screen radians), `size` from its centre.
inline std::array<Vec2, 3> oriented_triangle_corners(Vec2 c, double size, double angle) {
  const Vec2 fwd{std::cos(angle), std::sin(angle)}, n{-fwd.y, fwd.x};
  return {c + size * fwd, c - 0.6 * size * fwd + 0.55 * size * n, c - 0.6 * size * fwd - 0.55 * size * n};
}

}  // namespace swarmbox
