#pragma once
// A DrawList's vector description: one item per high-level drawing call, in pixel coordinates
// (x right, y down), kept beside the triangles when the list is asked to (DrawList::keep_vector),
// so the same calls give the same picture as SVG (svg.hpp) and as pixels.
#include <string>
#include <variant>
#include <vector>

#include "swarmbox/render/color.hpp"
#include "swarmbox/vec2.hpp"

namespace swarmbox {

enum class Align { left, center, right };
enum class VAlign { top, middle, baseline, bottom };

/// How far below the anchor the baseline lies, for text of `size` pixels. DejaVu: ascent ≈ 0.76 em,
/// cap height ≈ 0.73 em, descent ≈ 0.24 em.
inline double baseline_offset(VAlign valign, double size) {
  return valign == VAlign::top      ? 0.76 * size
         : valign == VAlign::middle ? 0.36 * size
         : valign == VAlign::bottom ? -0.24 * size
                                    : 0.0;
}

struct TriangleItem {
  Vec2 a, b, c;
  Color color;
};

/// An axis-aligned rectangle, one colour per corner (all four equal for a plain rectangle).
struct RectangleItem {
  Vec2 min, max;
  Color top_left, top_right, bottom_right, bottom_left;
  bool flat() const { return top_left == top_right && top_left == bottom_right && top_left == bottom_left; }
};

/// Viridis of values in [0, 1] at the corners, cut into `bands` flat bands (0: a smooth ramp).
struct ColormapItem {
  Vec2 min, max;
  double top_left, top_right, bottom_right, bottom_left;
  int bands;
};

struct DiscItem {
  Vec2 center;
  double radius;
  Color color;
};

/// A ring of the given line width, centred on the radius.
struct RingItem {
  Vec2 center;
  double radius, width;
  Color color;
};

/// A straight segment with flat ends.
struct LineItem {
  Vec2 a, b;
  double width;
  Color color;
};

/// Connected segments with round joins and flat ends.
struct PolylineItem {
  std::vector<Vec2> points;
  double width;
  Color color;
};

/// The region between two polylines of as many points (a confidence band), filled as one shape.
struct BandItem {
  std::vector<Vec2> lower, upper;
  Color color;
};

/// A shaft ending at `shaft_end` and a filled triangular head `tip`, `left`, `right`.
struct ArrowItem {
  Vec2 from, shaft_end, tip, left, right;
  double width;
  Color color;
};

/// Text anchored at `at` as Font::draw anchors it; `vertical`: turned a quarter counter-clockwise
/// about `at` (Font::draw_vertical, which centres it there).
struct TextItem {
  std::string text;
  Vec2 at;
  double size;  ///< pixels from descent to ascent: the size the font drew (stb_truetype's sense)
  double em;    ///< the font's em at that size [px]: SVG's font-size
  Color color;
  Align align = Align::left;
  VAlign valign = VAlign::baseline;
  bool vertical = false;
};

using VectorItem = std::variant<TriangleItem, RectangleItem, ColormapItem, DiscItem, RingItem, LineItem, PolylineItem,
                                BandItem, ArrowItem, TextItem>;

}  // namespace swarmbox
