#pragma once
// Everything a picture is made of, as triangles in pixel coordinates (x right, y down). Each
// vertex says which shape it belongs to, and the fragment shader computes the pixel's coverage of
// that shape analytically (distance to its edge): smooth edges at the cost of plain triangles.
// That is much cheaper on a software rasterizer than multisampling (see BENCHMARKS.md), and the
// geometry can be tested without OpenGL.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "swarmbox/render/color.hpp"
#include "swarmbox/render/vector_items.hpp"
#include "swarmbox/vec2.hpp"

namespace swarmbox {

/// How the fragment shader reads a vertex's shape parameters p0..p3.
enum class Shape : std::uint8_t {
  fill = 0,     ///< p0..p2: distances [px] to the triangle's three edges
  glyph = 1,    ///< p0, p1: font atlas coordinates
  ring = 2,     ///< p0, p1: offset [px] from the centre; p2 outer radius, p3 inner radius (0: a disc)
  segment = 3,  ///< p0: distance along [px], p1: across; p2 half width, p3 length
  colormap = 4  ///< p0: a value in [0, 1] shown through viridis; p1: number of bands (0: smooth)
};

struct Vertex {
  float x, y;            ///< pixels
  float p0, p1, p2, p3;  ///< shape parameters, interpolated across the triangle
  Color color;
  float shape;  ///< a Shape, as a float for the shader
};

/// While one lives, the DrawLists this thread makes are laid out for images `scale` times their
/// size: a figure at 300 dpi is laid out as at 100 and drawn 3× finer (text, lines and markers
/// keep their physical size whatever the dpi, as matplotlib's do). Nested: the innermost wins.
class FigureScale {
 public:
  explicit FigureScale(double scale);
  ~FigureScale();
  FigureScale(const FigureScale&) = delete;
  FigureScale& operator=(const FigureScale&) = delete;
  /// The scale in force on this thread (1 outside any FigureScale).
  static double current();

 private:
  double previous_;
};

/// Where a figure put a legend: its box and the vector items that draw it (layout checks read it).
struct LegendMark {
  Vec2 min, max;
  std::size_t first_item = 0, end_item = 0;  ///< vector_items()[first_item, end_item) are the legend's
};

class DrawList {
 public:
  /// Device pixels per unit of this list's coordinates (FigureScale::current() when it was made).
  double device_scale() const { return device_scale_; }
  void clear() {
    vertices_.clear();
    items_.clear();
    legends_.clear();
    legend_room_wanted_ = 0;
  }
  const std::vector<Vertex>& vertices() const { return vertices_; }
  bool empty() const { return vertices_.empty(); }

  /// Also keep one vector item per call below (for SVG, svg.hpp). Off by default: video frames
  /// draw millions of primitives and need only the triangles.
  void keep_vector(bool on) { keep_vector_ = on; }
  bool keeps_vector() const { return keep_vector_; }
  const std::vector<VectorItem>& vector_items() const { return items_; }
  /// Notes a legend's box; the items drawn since `first_item` are its own.
  void mark_legend(Vec2 min, Vec2 max, std::size_t first_item) { legends_.push_back({min, max, first_item, items_.size()}); }
  const std::vector<LegendMark>& legends() const { return legends_; }
  /// The room a legend that found no free corner wants beside the plot [px] (Axes::draw_legend
  /// notes it): a figure drawn again with that room puts it there. 0: every legend found one.
  void want_legend_room(double px) { legend_room_wanted_ = std::max(legend_room_wanted_, px); }
  double legend_room_wanted() const { return legend_room_wanted_; }
  /// Text's vector item: Font::draw records it, its glyph quads record nothing.
  void record_text(TextItem text);

  /// A filled triangle with smooth edges.
  void triangle(Vec2 a, Vec2 b, Vec2 c, Color color);
  /// An axis-aligned filled rectangle (sharp edges: meant for pixel-aligned boxes and colour maps).
  void rectangle(Vec2 min, Vec2 max, Color color);
  /// A rectangle whose corners have their own colours (for colour maps), sharp edges.
  void gradient_rectangle(Vec2 min, Vec2 max, Color top_left, Color top_right, Color bottom_right, Color bottom_left);
  /// A rectangle coloured by viridis from values at its corners, interpolated per pixel and cut into
  /// `bands` flat bands (0: a smooth ramp). Values are in [0, 1].
  void colormap_rectangle(Vec2 min, Vec2 max, double top_left, double top_right, double bottom_right,
                          double bottom_left, int bands);
  /// A textured quad of the font atlas; corners a b c d in order around it, with atlas coordinates.
  void glyph_quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Vec2 ta, Vec2 tb, Vec2 tc, Vec2 td, Color color);
  /// Filled disc.
  void disc(Vec2 center, double radius, Color color);
  /// A ring of the given line width, centred on the radius.
  void circle(Vec2 center, double radius, double width, Color color);
  void line(Vec2 a, Vec2 b, double width, Color color);
  /// Connected segments, with round joins.
  void polyline(const std::vector<Vec2>& points, double width, Color color);
  /// A shaft from `from` to `to` with a triangular head of the given length.
  void arrow(Vec2 from, Vec2 to, double width, double head, Color color);
  /// A filled triangle pointing along `angle`, a screen angle in radians (x right, y down).
  void oriented_triangle(Vec2 center, double size, double angle, Color color);
  /// The region between two polylines of as many points (a confidence band): one shape, smooth
  /// along its outline only, so a translucent band shows no seams where its pieces meet.
  void band(const std::vector<Vec2>& lower, const std::vector<Vec2>& upper, Color color);

 private:
  void push(Vec2 p, Color c, Shape s, float p0, float p1, float p2, float p3) {
    vertices_.push_back({static_cast<float>(p.x), static_cast<float>(p.y), p0, p1, p2, p3, c, static_cast<float>(s)});
  }
  // the triangles alone, for calls built of other calls (they record one item, not several)
  void fill_triangle(Vec2 a, Vec2 b, Vec2 c, Color color);
  // smooth only along the edges asked for: bc, ca, ab
  void fill_triangle(Vec2 a, Vec2 b, Vec2 c, Color color, bool smooth_bc, bool smooth_ca, bool smooth_ab);
  void fill_ring(Vec2 center, double radius, double width, Color color);
  void fill_segment(Vec2 a, Vec2 b, double width, Color color);

  std::vector<Vertex> vertices_;
  std::vector<VectorItem> items_;
  std::vector<LegendMark> legends_;
  double legend_room_wanted_ = 0;
  bool keep_vector_ = false;
  double device_scale_ = FigureScale::current();
};

/// A DrawList that keeps its vector items from the start: a figure's, so it can also be SVG.
struct VectorDrawList : DrawList {
  VectorDrawList() { keep_vector(true); }
};

}  // namespace swarmbox
