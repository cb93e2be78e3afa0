#include "swarmbox/render/draw_list.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "compound_shapes.hpp"

namespace swarmbox {
namespace {

// Shapes are drawn on quads one pixel larger than the shape, so the coverage can fade out.
constexpr double kFeather = 1.0;
// Sharp shapes: edge distances so large the coverage is 1 everywhere.
constexpr float kFar = 1e6f;

float f(double v) {
  return static_cast<float>(v);
}

// distance from p to the line through a and b, positive on the side of c
double edge_distance(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 d = b - a;
  const double length = norm(d);
  return length > 0 ? std::abs((c.x - a.x) * d.y - (c.y - a.y) * d.x) / length : 0.0;
}

}  // namespace

namespace {
thread_local double figure_scale = 1.0;
}  // namespace

FigureScale::FigureScale(double scale) : previous_(figure_scale) {
  figure_scale = scale;
}

FigureScale::~FigureScale() {
  figure_scale = previous_;
}

double FigureScale::current() {
  return figure_scale;
}

void DrawList::record_text(TextItem text) {
  if (keep_vector_) items_.emplace_back(std::move(text));
}

void DrawList::triangle(Vec2 a, Vec2 b, Vec2 c, Color color) {
  if (keep_vector_) items_.emplace_back(TriangleItem{a, b, c, color});
  fill_triangle(a, b, c, color);
}

void DrawList::fill_triangle(Vec2 a, Vec2 b, Vec2 c, Color color) {
  fill_triangle(a, b, c, color, true, true, true);
}

void DrawList::fill_triangle(Vec2 a, Vec2 b, Vec2 c, Color color, bool smooth_bc, bool smooth_ca, bool smooth_ab) {
  // each vertex: its distance to the opposite edge, 0 to the two edges through it; interpolation
  // gives every pixel its distance to all three edges. An edge not smoothed is far from everything.
  const double ha = edge_distance(b, c, a), hb = edge_distance(c, a, b), hc = edge_distance(a, b, c);
  const float bc0 = smooth_bc ? 0 : kFar, ca0 = smooth_ca ? 0 : kFar, ab0 = smooth_ab ? 0 : kFar;
  push(a, color, Shape::fill, smooth_bc ? f(ha) : kFar, ca0, ab0, 0);
  push(b, color, Shape::fill, bc0, smooth_ca ? f(hb) : kFar, ab0, 0);
  push(c, color, Shape::fill, bc0, ca0, smooth_ab ? f(hc) : kFar, 0);
}

void DrawList::band(const std::vector<Vec2>& lower, const std::vector<Vec2>& upper, Color color) {
  const std::size_t n = std::min(lower.size(), upper.size());
  if (n < 2) return;
  if (keep_vector_) items_.emplace_back(BandItem{{lower.begin(), lower.begin() + n}, {upper.begin(), upper.begin() + n}, color});
  // each piece two triangles, smooth along the band's outline: its lower and upper lines and its ends
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec2 lo = lower[i], hi = upper[i], hi2 = upper[i + 1], lo2 = lower[i + 1];
    fill_triangle(lo, hi, hi2, color, true, false, i == 0);       // edges hi–hi2 (upper), hi2–lo, lo–hi (start)
    fill_triangle(lo, hi2, lo2, color, i + 2 == n, true, false);  // edges hi2–lo2 (end), lo2–lo (lower), lo–hi2
  }
}

void DrawList::rectangle(Vec2 lo, Vec2 hi, Color color) {
  gradient_rectangle(lo, hi, color, color, color, color);
}

void DrawList::gradient_rectangle(Vec2 lo, Vec2 hi, Color tl, Color tr, Color br, Color bl) {
  if (keep_vector_) items_.emplace_back(RectangleItem{lo, hi, tl, tr, br, bl});
  const Vec2 a = lo, b{hi.x, lo.y}, c = hi, d{lo.x, hi.y};
  for (auto [p, col] : {std::pair{a, tl}, {b, tr}, {c, br}, {a, tl}, {c, br}, {d, bl}})
    push(p, col, Shape::fill, kFar, kFar, kFar, 0);
}

void DrawList::colormap_rectangle(Vec2 lo, Vec2 hi, double tl, double tr, double br, double bl, int bands) {
  if (keep_vector_) items_.emplace_back(ColormapItem{lo, hi, tl, tr, br, bl, bands});
  const Vec2 a = lo, b{hi.x, lo.y}, c = hi, d{lo.x, hi.y};
  const auto n = static_cast<float>(bands);
  for (auto [p, t] : {std::pair{a, tl}, {b, tr}, {c, br}, {a, tl}, {c, br}, {d, bl}})
    push(p, colors::white, Shape::colormap, f(t), n, 0, 0);
}

void DrawList::glyph_quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Vec2 ta, Vec2 tb, Vec2 tc, Vec2 td, Color color) {
  for (auto [p, t] : {std::pair{a, ta}, {b, tb}, {c, tc}, {a, ta}, {c, tc}, {d, td}})
    push(p, color, Shape::glyph, f(t.x), f(t.y), 0, 0);
}

void DrawList::circle(Vec2 center, double radius, double width, Color color) {
  if (keep_vector_) items_.emplace_back(RingItem{center, radius, width, color});
  fill_ring(center, radius, width, color);
}

void DrawList::fill_ring(Vec2 center, double radius, double width, Color color) {
  const double outer = radius + width / 2, inner = std::max(0.0, radius - width / 2);
  const double e = outer + kFeather;
  const Vec2 corners[4] = {{-e, -e}, {e, -e}, {e, e}, {-e, e}};
  for (int k : {0, 1, 2, 0, 2, 3})
    push(center + corners[k], color, Shape::ring, f(corners[k].x), f(corners[k].y), f(outer), f(inner));
}

void DrawList::disc(Vec2 center, double radius, Color color) {
  if (keep_vector_) items_.emplace_back(DiscItem{center, radius, color});
  fill_ring(center, radius / 2, radius, color);
}

void DrawList::line(Vec2 a, Vec2 b, double width, Color color) {
  if (keep_vector_ && (a.x != b.x || a.y != b.y)) items_.emplace_back(LineItem{a, b, width, color});
  fill_segment(a, b, width, color);
}

void DrawList::fill_segment(Vec2 a, Vec2 b, double width, Color color) {
  const Vec2 d = b - a;
  const double length = norm(d);
  if (length == 0.0) return;
  const Vec2 u = (1.0 / length) * d, n{-u.y, u.x};
  const double half = width / 2, e = half + kFeather;
  // corners in (along, across) coordinates, the quad grown by the feather on every side
  const double along[4] = {-kFeather, length + kFeather, length + kFeather, -kFeather};
  const double across[4] = {-e, -e, e, e};
  for (int k : {0, 1, 2, 0, 2, 3})
    push(a + along[k] * u + across[k] * n, color, Shape::segment, f(along[k]), f(across[k]), f(half), f(length));
}

void DrawList::polyline(const std::vector<Vec2>& points, double width, Color color) {
  if (keep_vector_ && points.size() >= 2) items_.emplace_back(PolylineItem{points, width, color});
  polyline_pieces(
      points, width, [&](Vec2 a, Vec2 b) { fill_segment(a, b, width, color); },
      [&](Vec2 c, double radius, double ring) { fill_ring(c, radius, ring, color); });
}

void DrawList::arrow(Vec2 from, Vec2 to, double width, double head, Color color) {
  const auto pieces = arrow_pieces(from, to, head);
  if (!pieces) return;
  if (keep_vector_)
    items_.emplace_back(ArrowItem{from, pieces->shaft_end, to, pieces->left, pieces->right, width, color});
  fill_segment(from, pieces->shaft_end, width, color);
  fill_triangle(pieces->tip, pieces->left, pieces->right, color);
}

void DrawList::oriented_triangle(Vec2 c, double size, double angle, Color color) {
  const auto corners = oriented_triangle_corners(c, size, angle);
  triangle(corners[0], corners[1], corners[2], color);
}

}  // namespace swarmbox
