#include "rectangle_raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace swarmbox {
namespace {

// the same table as the fragment shader's (osmesa_canvas.cpp)
constexpr std::array<std::array<double, 3>, 9> kViridis{{{0.267, 0.005, 0.329},
                                                         {0.279, 0.175, 0.483},
                                                         {0.230, 0.322, 0.546},
                                                         {0.173, 0.449, 0.558},
                                                         {0.128, 0.567, 0.551},
                                                         {0.134, 0.659, 0.518},
                                                         {0.267, 0.749, 0.441},
                                                         {0.478, 0.821, 0.318},
                                                         {0.993, 0.906, 0.144}}};

std::uint8_t byte(double unit) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(unit, 0.0, 1.0) * 255.0));
}

// The canvas draws a rectangle as the triangles (top-left, top-right, bottom-right) and
// (top-left, bottom-right, bottom-left), interpolating each corner's value linearly over each.
// (u, v) in [0, 1]² is the position in the rectangle.
double interpolate(double u, double v, double tl, double tr, double br, double bl) {
  return u >= v ? tl + u * (tr - tl) + v * (br - tr) : tl + v * (bl - tl) + u * (br - bl);
}

Color colormap_color(const ColormapItem& c, double u, double v) {
  double t = std::clamp(interpolate(u, v, c.top_left, c.top_right, c.bottom_right, c.bottom_left), 0.0, 1.0);
  if (c.bands > 0) {
    const double n = c.bands;
    t = (std::min(std::floor(t * n), n - 1.0) + 0.5) / n;
  }
  return viridis(t);
}

Color gradient_color(const RectangleItem& r, double u, double v) {
  auto channel = [&](std::uint8_t Color::*k) {
    return byte(interpolate(u, v, r.top_left.*k, r.top_right.*k, r.bottom_right.*k, r.bottom_left.*k) / 255.0);
  };
  return {channel(&Color::r), channel(&Color::g), channel(&Color::b), channel(&Color::a)};
}

struct Bounds {
  Vec2 min, max;
};

Bounds bounds_of(const VectorItem& item) {
  if (const auto* c = std::get_if<ColormapItem>(&item)) return {c->min, c->max};
  const auto& r = std::get<RectangleItem>(item);
  return {r.min, r.max};
}

}  // namespace

Color viridis(double t) {
  const double x = std::clamp(t, 0.0, 1.0) * 8.0;
  const auto k = static_cast<std::size_t>(std::min(7.0, std::floor(x)));
  const double w = x - static_cast<double>(k);
  auto mixed = [&](std::size_t c) { return byte(kViridis[k][c] + w * (kViridis[k + 1][c] - kViridis[k][c])); };
  return {mixed(0), mixed(1), mixed(2), 255};
}

RasterPatch rasterize_rectangles(const std::vector<const VectorItem*>& rectangles) {
  constexpr double kHuge = std::numeric_limits<double>::max();
  Bounds all{{kHuge, kHuge}, {-kHuge, -kHuge}};
  for (const VectorItem* item : rectangles) {
    const Bounds b = bounds_of(*item);
    all.min = {std::min({all.min.x, b.min.x, b.max.x}), std::min({all.min.y, b.min.y, b.max.y})};
    all.max = {std::max({all.max.x, b.min.x, b.max.x}), std::max({all.max.y, b.min.y, b.max.y})};
  }
  RasterPatch patch;
  if (rectangles.empty() || !(all.max.x > all.min.x) || !(all.max.y > all.min.y)) return patch;
  patch.x = static_cast<int>(std::floor(all.min.x));
  patch.y = static_cast<int>(std::floor(all.min.y));
  const int w = static_cast<int>(std::ceil(all.max.x)) - patch.x, h = static_cast<int>(std::ceil(all.max.y)) - patch.y;
  patch.image = Image(w, h, Color{0, 0, 0, 0});

  for (const VectorItem* item : rectangles) {
    const Bounds b = bounds_of(*item);
    const Vec2 lo{std::min(b.min.x, b.max.x), std::min(b.min.y, b.max.y)};
    const Vec2 hi{std::max(b.min.x, b.max.x), std::max(b.min.y, b.max.y)};
    if (!(hi.x > lo.x) || !(hi.y > lo.y)) continue;
    // the pixels whose centre lies inside, half-open so that neighbours share no pixel
    const int x0 = static_cast<int>(std::ceil(lo.x - 0.5)), x1 = static_cast<int>(std::ceil(hi.x - 0.5));
    const int y0 = static_cast<int>(std::ceil(lo.y - 0.5)), y1 = static_cast<int>(std::ceil(hi.y - 0.5));
    for (int py = y0; py < y1; ++py)
      for (int px = x0; px < x1; ++px) {
        // (u, v) from the corner the item calls `min`, so the corners keep their names when flipped
        const double u = (px + 0.5 - b.min.x) / (b.max.x - b.min.x), v = (py + 0.5 - b.min.y) / (b.max.y - b.min.y);
        const Color c = std::holds_alternative<ColormapItem>(*item)
                            ? colormap_color(std::get<ColormapItem>(*item), u, v)
                            : gradient_color(std::get<RectangleItem>(*item), u, v);
        const std::size_t i = (static_cast<std::size_t>(py - patch.y) * static_cast<std::size_t>(w) +
                               static_cast<std::size_t>(px - patch.x)) *
                              4;
        // over what is there already (the canvas blends by alpha the same way)
        const double a = c.a / 255.0, keep = 1.0 - a;
        auto& px_rgba = patch.image.rgba;
        const double below_a = px_rgba[i + 3] / 255.0, out_a = a + below_a * keep;
        auto over = [&](std::size_t k, std::uint8_t top) {
          const double below = px_rgba[i + k] / 255.0 * below_a;
          px_rgba[i + k] = out_a > 0 ? byte((top / 255.0 * a + below * keep) / out_a) : 0;
        };
        over(0, c.r);
        over(1, c.g);
        over(2, c.b);
        px_rgba[i + 3] = byte(out_a);
      }
  }
  return patch;
}

}  // namespace swarmbox
