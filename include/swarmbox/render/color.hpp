#pragma once
// Colours: 8-bit RGBA and a qualitative palette for robots. (The field's colour map, viridis, is
// applied per pixel in the canvas's fragment shader.)
#include <cstddef>
#include <cstdint>

namespace swarmbox {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Color&, const Color&) = default;
};

/// The same colour with another opacity (0..1).
Color with_alpha(Color c, double alpha);
/// Linear mix: t = 0 gives a, t = 1 gives b.
Color mix(Color a, Color b, double t);

/// Robot i's colour: Tableau's 10-colour qualitative palette, cycling for many robots.
Color robot_color(std::size_t i);

namespace colors {
inline constexpr Color white{255, 255, 255, 255};
inline constexpr Color black{0, 0, 0, 255};
inline constexpr Color text{34, 34, 34, 255};
inline constexpr Color axis{60, 60, 60, 255};
inline constexpr Color grid{225, 225, 225, 255};
inline constexpr Color obstacle{120, 120, 128, 255};
inline constexpr Color goal{214, 39, 40, 255};
inline constexpr Color collision{230, 20, 20, 255};
inline constexpr Color meeting{20, 20, 20, 255};  ///< predicted consensus points
inline constexpr Color background{255, 255, 255, 255};  // white: figures go on paper
}  // namespace colors

}  // namespace swarmbox
