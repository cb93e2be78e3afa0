#include "swarmbox/render/color.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>

namespace swarmbox {
namespace {

std::uint8_t channel(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

// Tableau 10
constexpr Color kPalette[] = {{31, 119, 180, 255},  {255, 127, 14, 255}, {44, 160, 44, 255},   {214, 39, 40, 255},
                              {148, 103, 189, 255}, {140, 86, 75, 255},  {227, 119, 194, 255}, {127, 127, 127, 255},
                              {188, 189, 34, 255},  {23, 190, 207, 255}};

// viridis sampled at 9 evenly spaced points (matplotlib's values), interpolated linearly
constexpr double kViridis[9][3] = {{0.267, 0.005, 0.329}, {0.279, 0.175, 0.483}, {0.230, 0.322, 0.546},
                                   {0.173, 0.449, 0.558}, {0.128, 0.567, 0.551}, {0.134, 0.659, 0.518},
                                   {0.267, 0.749, 0.441}, {0.478, 0.821, 0.318}, {0.993, 0.906, 0.144}};

}  // namespace

Color with_alpha(Color c, double alpha) {
  c.a = channel(alpha * 255.0);
  return c;
}

Color mix(Color a, Color b, double t) {
  return {channel(a.r + (b.r - a.r) * t), channel(a.g + (b.g - a.g) * t), channel(a.b + (b.b - a.b) * t),
          channel(a.a + (b.a - a.a) * t)};
}

Color robot_color(std::size_t i) {
  return kPalette[i % std::size(kPalette)];
}

Color viridis(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 8.0;
  const int k = std::min(7, static_cast<int>(t));
  const double f = t - k;
  Color c;
  c.r = channel(255.0 * (kViridis[k][0] + f * (kViridis[k + 1][0] - kViridis[k][0])));
  c.g = channel(255.0 * (kViridis[k][1] + f * (kViridis[k + 1][1] - kViridis[k][1])));
  c.b = channel(255.0 * (kViridis[k][2] + f * (kViridis[k + 1][2] - kViridis[k][2])));
  return c;
}

}  // namespace swarmbox
