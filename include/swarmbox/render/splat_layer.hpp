#pragma once
// Pictures drawn on the CPU: video frames, whose swarms (network edges, trails, robots, contact
// rings, velocity arrows) are hundreds of thousands of small shapes that would cost the OpenGL
// canvas (a software rasterizer, llvmpipe) a quad each. Shapes are recorded in order, then
// rasterized by bands of rows on the workers (parallel.hpp), in floats, and rounded once to RGBA
// bytes. Coverage is computed as the canvas's fragment shader computes it (distance of the pixel
// centre to the shape's edge; text sampled bilinearly from the font atlas), so the look is the
// same; and since each pixel sees the shapes in the order they were drawn, the bytes are the same
// whatever the number of threads.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "swarmbox/render/color.hpp"
#include "swarmbox/render/draw_list.hpp"
#include "swarmbox/render/image.hpp"
#include "swarmbox/sim/huge_pages.hpp"
#include "swarmbox/vec2.hpp"

namespace swarmbox {

class Font;

class SplatLayer {
 public:
  /// Sizes the layer and forgets its shapes; the pixels are cleared by rasterize().
  void reset(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t shapes() const { return shapes_.size() + piece_shapes_; }
  bool empty() const { return shapes() == 0; }

  /// The shapes, as DrawList draws them (pixel coordinates, x right, y down).
  void triangle(Vec2 a, Vec2 b, Vec2 c, Color color);
  void disc(Vec2 center, double radius, Color color);
  /// A ring of the given line width, centred on the radius.
  void circle(Vec2 center, double radius, double width, Color color);
  /// A segment with flat ends.
  void line(Vec2 a, Vec2 b, double width, Color color);
  /// Connected segments, with round joins.
  void polyline(const std::vector<Vec2>& points, double width, Color color);
  /// A shaft from `from` to `to` with a triangular head of the given length.
  void arrow(Vec2 from, Vec2 to, double width, double head, Color color);
  /// A filled triangle pointing along `angle`, a screen angle in radians (x right, y down).
  void oriented_triangle(Vec2 center, double size, double angle, Color color);

  /// A glyph quad: the axis-aligned box [min, max] showing the font atlas's [tex_min, tex_max].
  /// All glyphs of a layer come from one font (std::invalid_argument otherwise).
  void glyph(Vec2 min, Vec2 max, Vec2 tex_min, Vec2 tex_max, Color color, const Font& font);
  /// Adds what a list kept as vector items (DrawList::keep_vector: discs, rings, lines, polylines,
  /// arrows, triangles), then its text as glyphs of `font` (text last, over the rest). Other
  /// items (rectangles, colour maps) are not drawn.
  void draw(const DrawList& list, const Font& font);

  /// Whether discs', rings' and segments' boxes are cut to where their coverage can be above 0
  /// (the default), or kept to whole pixels beyond their extent as triangles' are: the same bytes
  /// either way, which a test checks through this switch.
  void cut_boxes_to_support(bool on) { cut_to_support_ = on; }

  /// Shapes recorded by parallel workers: begin_parts(parts) readies `parts` pieces, layers of
  /// this one's size for workers to draw into (piece(p) for part p, each from one thread at a
  /// time); end_parts() appends the pieces' shapes in part order, so the layer ends as if the parts
  /// had been drawn one after another on one thread: the same bytes whatever the number of threads.
  /// (The pieces' shapes stay where they were drawn, in order with the layer's own: no copy.)
  void begin_parts(std::size_t parts);
  SplatLayer& piece(std::size_t part) { return *pieces_[first_piece_ + part]; }
  void end_parts();

  /// Draws the shapes, in the order given, over a transparent layer: pixels() is premultiplied.
  void rasterize();
  /// Draws the shapes over an opaque background straight into `out` (resized to the layer).
  void rasterize(Color background, Image& out);
  /// Premultiplied RGBA, rows top-down, width·height·4 bytes (after rasterize()).
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }

 private:
  enum class Kind : std::uint8_t { triangle, ring, segment, glyph };
  // one cache line; no member initialisers, so that the list grows without writing a shape twice
  struct alignas(16) Shape {
    Kind kind;
    std::uint8_t rgba[4];
    std::int16_t x0, y0, x1, y1;  // pixels that may be covered: [x0, x1] × [y0, y1]
    float p[12];                  // the kind's parameters (splat_layer.cpp)
  };
  // A shape's twelve parameters, four floats to a register (GCC's and Clang's vector extension):
  // a shape is built in registers and written to the list whole (place).
  typedef float Params4 __attribute__((vector_size(16)));
  struct Params {
    Params4 a, b, c;
  };
  // Appends a shape of these parameters whose box is the pixels within half a pixel of its
  // extent [lo, hi] (whole pixels: floor(lo − ½) to floor(hi + ½)), and, where its coverage is
  // known to be 0 at every pixel centre `support` or more beyond the extent, only the pixels whose
  // centres lie closer; or drops it (off the layer, a parameter not finite).
  // A ring's coverage follows the distance to its centre alone (support ½), a segment's the
  // distances across and along it (½ to 0.71 beyond its box, by its angle): a big swarm's discs
  // and edges lose a row and a column, blocks of four pixels the rasterizer would have evaluated to
  // nothing. A triangle's sharp corner covers further (its two edges' distances are each under the
  // pixel's): it keeps whole pixels.
  // The shape is written with stores that bypass the caches: a frame's shapes are read by
  // whichever worker draws their band, and rewriting lines another core had read waits for that
  // core's copies (24 MB of shapes: 9–12 ms on two cores here, against 1 ms streamed). The workers
  // make such stores visible to each other at the end of each task (parallel.cpp).
  void place(Kind kind, Color color, const Params& p, double lo_x, double lo_y, double hi_x, double hi_y,
             double support = kNoSupport);
  static constexpr double kNoSupport = 1e300;
  void fill_ring(Vec2 center, double outer, double inner, Color color);
  using Shapes = std::vector<Shape, HugePageAllocatorNoFill<Shape>>;
  // shapes [begin, end) of one list, in drawing order with the others: the layer's own (kOwn) or
  // piece `source`'s (an index, not a pointer: a layer moved keeps its runs)
  static constexpr std::size_t kOwn = static_cast<std::size_t>(-1);
  struct Run {
    std::size_t source, begin, end;
  };
  const Shapes& shapes_of(const Run& run) const { return run.source == kOwn ? shapes_ : pieces_[run.source]->shapes_; }
  const ScratchVector<std::uint32_t>& rows_of(const Run& run) const {
    return run.source == kOwn ? rows_ : pieces_[run.source]->rows_;
  }
  void close_run();
  void draw_rows(int y0, int y1, const Shape* const* order, std::size_t count, const float* background,
                 std::uint8_t* out);
  void rasterize_into(const float* background, std::uint8_t* out);

  int width_ = 0, height_ = 0;
  bool cut_to_support_ = true;
  const Font* font_ = nullptr;
  // a 100,000-robot frame's shapes are tens of megabytes: huge pages spare their first touches
  Shapes shapes_;
  // each shape's first and last row (16 bits each), apart from the shape: binning the shapes by
  // band reads these alone, so a shape's cache line is read only by the worker that draws its
  // band (on two cores, rewriting 24 MB of lines the other core had read cost 12 ms, not 2)
  ScratchVector<std::uint32_t> rows_;
  std::vector<Run> runs_;         // the shapes in drawing order, up to shapes_[open_ ..)
  std::size_t open_ = 0;          // where the layer's own shapes not yet in runs_ begin
  std::size_t piece_shapes_ = 0;  // shapes held by the pieces in runs_
  std::vector<std::uint32_t> band_start_;  // rasterize's bins: each band's shapes
  std::vector<std::uint32_t> bin_slots_;   // each run's count in each band, then its next slot there
  ScratchVector<const Shape*> band_shapes_;
  std::vector<std::uint8_t> pixels_;
  std::vector<std::unique_ptr<SplatLayer>> pieces_;  // begin_parts's, kept with their capacity
  std::size_t pieces_used_ = 0, first_piece_ = 0, parts_ = 0;
};

}  // namespace swarmbox
