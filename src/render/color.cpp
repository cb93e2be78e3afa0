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

}  // namespace swarmbox
