#include "swarmbox/render/splat_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <variant>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "compound_shapes.hpp"
#include "swarmbox/render/font.hpp"
#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {
namespace {

// Rows per band: the unit of work of rasterize(). Shapes are binned by band, in drawing order.
constexpr int kBandRows = 16;
// Shapes are drawn where the coverage may be above zero: half a pixel beyond their edge.
constexpr double kReach = 0.5;
// How much further than exactly computed a shape's coverage may reach in the rasterizer's floats,
// for coordinates and lengths up to `magnitude` pixels (24 bits: 6e-8 of them, a few times over),
// and a hundredth of a pixel, as clip_span's margin.
double rounding_slack(double magnitude) {
  return 0.01 + 1e-6 * magnitude;
}
// A shape's first and last row in 32 bits (SplatLayer::rows_), and the bands they fall in.
std::uint32_t packed_rows(std::int16_t first, std::int16_t last) {
  return static_cast<std::uint32_t>(first) << 16 | static_cast<std::uint32_t>(last);
}
std::uint32_t first_band(std::uint32_t rows) {
  return (rows >> 16) / kBandRows;
}
std::uint32_t last_band(std::uint32_t rows) {
  return (rows & 0xffffu) / kBandRows;
}
// Frames of this many shapes are binned on the workers, a run each.
constexpr std::size_t kParallelBinningFrom = 50000;
// Shapes whose box is narrower than this many pixels are drawn without narrowing each row's span.
constexpr int kSmallBox = 8;

float f(double v) {
  return static_cast<float>(v);
}

// Four floats in one register (GCC's vector extension): four neighbouring pixels' values of one
// channel, or one pixel's premultiplied r, g, b, a.
typedef float Float4 __attribute__((vector_size(16)));

inline Float4 load4(const float* p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(float* p, Float4 v) {
  std::memcpy(p, &v, sizeof v);
}

// A band is drawn in four planes (r, g, b, a: premultiplied, 0..1), each row `stride` floats with
// room past the width for a group of four: four neighbouring pixels are one register a channel.
// Premultiplied "over" of the colour at coverage c, channel by channel:
//   px = colour·c + px·(1 − colour_a·c)

// the pixels at px[0 .. lanes) (of four) covered c, the others left as they were: a coverage of 0
// leaves a pixel's bits as they are (colour·0 = +0, px·1 = px), so the masked lanes blend too
inline void blend4(float* px, std::size_t plane, Float4 color, Float4 c, int lanes) {
  const Float4 lane{0.0f, 1.0f, 2.0f, 3.0f}, zero{0.0f, 0.0f, 0.0f, 0.0f};
  c = ((c > zero) & (lane < static_cast<float>(lanes))) ? c : zero;
  const Float4 keep = 1.0f - color[3] * c;
  for (std::size_t ch = 0; ch < 4; ++ch) store4(px + ch * plane, color[ch] * c + load4(px + ch * plane) * keep);
}

// one pixel covered c > 0
inline void blend1(float* px, std::size_t plane, Float4 color, float c) {
  const float keep = 1.0f - color[3] * c;
  for (std::size_t ch = 0; ch < 4; ++ch) px[ch * plane] = color[ch] * c + px[ch * plane] * keep;
}

inline Float4 min4(Float4 a, Float4 b) {
  return a < b ? a : b;
}
inline Float4 abs4(Float4 a) {
  return a < 0.0f ? -a : a;
}
// the coverage of four pixels from the distances [px] of their centres inside the shape's edge
inline Float4 cover4(Float4 distance_inside) {
  const Float4 c = distance_inside + 0.5f;
  const Float4 zero{0, 0, 0, 0}, one{1, 1, 1, 1};
  return c < zero ? zero : (c > one ? one : c);
}

// IEEE square roots, four at a time (the same bits as std::sqrt)
inline Float4 sqrt4(Float4 a) {
#if defined(__SSE__)
  return reinterpret_cast<Float4>(_mm_sqrt_ps(reinterpret_cast<__m128>(a)));
#else
  return Float4{std::sqrt(a[0]), std::sqrt(a[1]), std::sqrt(a[2]), std::sqrt(a[3])};
#endif
}

Float4 premultiplied(Color c) {
  const float a = static_cast<float>(c.a) / 255.0f;
  return Float4{static_cast<float>(c.r) / 255.0f * a, static_cast<float>(c.g) / 255.0f * a,
                static_cast<float>(c.b) / 255.0f * a, a};
}

// 1/m, or 0 where m is about 0 (clip_span then tests k alone)
float inverse(double m) {
  return std::fabs(m) < 1e-6 ? 0.0f : static_cast<float>(1.0 / m);
}

// Narrows [x_lo, x_hi] (pixel centres) to where lo < k + m·x < hi (inv_m = 1/m, or 0 where m is
// about 0), give or take a hundredth of a pixel: pixels just outside get zero coverage anyway,
// so rounding cannot drop one that counts.
// Where m is about 0 the test is k alone, which leaves m·x out (up to 1e-6 x): not conservative, so
// small shapes, drawn without narrowing, still make it (the same rows drawn, the same bytes).
inline bool flat_excludes(float k, float inv_m, float lo, float hi) {
  return inv_m == 0.0f && !(k > lo - 1e-3f && k < hi + 1e-3f);
}
inline void clip_span(float k, float inv_m, float lo, float hi, float& x_lo, float& x_hi) {
  if (inv_m == 0.0f) {
    if (flat_excludes(k, inv_m, lo, hi)) x_lo = 1.0f, x_hi = 0.0f;
    return;
  }
  float a = (lo - k) * inv_m, b = (hi - k) * inv_m;
  if (a > b) std::swap(a, b);
  x_lo = std::max(x_lo, a - 0.01f);
  x_hi = std::min(x_hi, b + 0.01f);
}

// The pixels [first, last] whose centres x + 0.5 lie in [x_lo, x_hi], for 0.5 ≤ x_lo.
inline void pixel_span(float x_lo, float x_hi, int& first, int& last) {
  if (!(x_lo <= x_hi)) {
    first = 1, last = 0;
    return;
  }
  const float a = x_lo - 0.5f, b = x_hi - 0.5f;  // both ≥ 0: truncation is floor
  first = static_cast<int>(a);
  first += static_cast<float>(first) < a;
  last = static_cast<int>(b);
}

}  // namespace

void SplatLayer::reset(int width, int height) {
  width_ = width;
  height_ = height;
  shapes_.clear();
  rows_.clear();
  runs_.clear();
  open_ = piece_shapes_ = pieces_used_ = parts_ = 0;
  font_ = nullptr;
}

void SplatLayer::place(Kind kind, Color color, const Params& p, double lo_x, double lo_y, double hi_x, double hi_y,
                       double support) {
  static_assert(sizeof(Shape) == 64 && alignof(Shape) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__,
                "a shape is one cache line, aligned by operator new (HugePageAllocator below 2 MiB)");
  // a NaN corner, an infinite slope: nothing to draw (x − x is 0 for finite x alone)
  const Params4 zero = (p.a - p.a) + (p.b - p.b) + (p.c - p.c);
  if (!(zero[0] == 0.0f && zero[1] == 0.0f && zero[2] == 0.0f && zero[3] == 0.0f)) return;
  double x0 = std::floor(lo_x - kReach), y0 = std::floor(lo_y - kReach);
  double x1 = std::floor(hi_x + kReach), y1 = std::floor(hi_y + kReach);
  if (cut_to_support_ && support < kReach + 1.0) {
    // only the pixels whose centres lie less than `support` beyond the extent: the others'
    // coverage is 0, so leaving them out changes no byte
    x0 = std::max(x0, std::floor(lo_x - support - 0.5) + 1.0);
    y0 = std::max(y0, std::floor(lo_y - support - 0.5) + 1.0);
    x1 = std::min(x1, std::ceil(hi_x + support - 0.5) - 1.0);
    y1 = std::min(y1, std::ceil(hi_y + support - 0.5) - 1.0);
  }
  lo_x = std::max(0.0, x0);
  lo_y = std::max(0.0, y0);
  hi_x = std::min(width_ - 1.0, x1);
  hi_y = std::min(height_ - 1.0, y1);
  if (!(lo_x <= hi_x && lo_y <= hi_y)) return;  // off the layer (or NaN)
  const auto box_x0 = static_cast<std::int16_t>(lo_x), box_y0 = static_cast<std::int16_t>(lo_y);
  const auto box_x1 = static_cast<std::int16_t>(hi_x), box_y1 = static_cast<std::int16_t>(hi_y);
  Shape* to = &shapes_.emplace_back();  // nothing written yet (HugePageAllocatorNoFill)
  rows_.push_back(packed_rows(box_y0, box_y1));
#if defined(__SSE2__)
  // the line in four registers, written around the caches (a whole line at once, not first read)
  static_assert(offsetof(Shape, rgba) == 1 && offsetof(Shape, x0) == 6 && offsetof(Shape, y0) == 8 &&
                offsetof(Shape, x1) == 10 && offsetof(Shape, y1) == 12 && offsetof(Shape, p) == 16);
  const auto u16 = [](std::int16_t v) { return static_cast<std::uint64_t>(static_cast<std::uint16_t>(v)); };
  const std::uint64_t low = static_cast<std::uint64_t>(kind) | std::uint64_t{color.r} << 8 |
                            std::uint64_t{color.g} << 16 | std::uint64_t{color.b} << 24 | std::uint64_t{color.a} << 32 |
                            u16(box_x0) << 48;
  const std::uint64_t high = u16(box_y0) | u16(box_x1) << 16 | u16(box_y1) << 32;
  auto* line = reinterpret_cast<__m128i*>(to);
  _mm_stream_si128(line, _mm_set_epi64x(static_cast<long long>(high), static_cast<long long>(low)));
  _mm_stream_si128(line + 1, reinterpret_cast<__m128i>(p.a));
  _mm_stream_si128(line + 2, reinterpret_cast<__m128i>(p.b));
  _mm_stream_si128(line + 3, reinterpret_cast<__m128i>(p.c));
#else
  *to = Shape{kind, {color.r, color.g, color.b, color.a}, box_x0, box_y0, box_x1, box_y1, {}};
  std::memcpy(to->p, &p, sizeof to->p);
#endif
}

void SplatLayer::close_run() {
  if (shapes_.size() > open_) runs_.push_back({kOwn, open_, shapes_.size()});
  open_ = shapes_.size();
}

void SplatLayer::begin_parts(std::size_t parts) {
  // fresh pieces each time: the pieces of an earlier call this frame still hold their shapes
  first_piece_ = pieces_used_;
  pieces_used_ += parts;
  while (pieces_.size() < pieces_used_) pieces_.push_back(std::make_unique<SplatLayer>());
  for (std::size_t part = 0; part < parts; ++part) {
    piece(part).reset(width_, height_);
    piece(part).cut_to_support_ = cut_to_support_;
  }
  parts_ = parts;
}

void SplatLayer::end_parts() {
  // checked before anything is joined: a throw leaves the layer as it was
  const Font* font = font_;
  for (std::size_t part = 0; part < parts_; ++part) {
    const SplatLayer& p = piece(part);
    if (p.font_ && font && p.font_ != font) throw std::invalid_argument("a SplatLayer's glyphs must all come from one font");
    if (p.font_) font = p.font_;
    if (!p.runs_.empty()) throw std::logic_error("a SplatLayer's pieces do not draw in parts");
  }
  font_ = font;
  close_run();
  for (std::size_t part = 0; part < parts_; ++part) {
    const SplatLayer& p = piece(part);
    if (p.shapes_.empty()) continue;
    runs_.push_back({first_piece_ + part, 0, p.shapes_.size()});
    piece_shapes_ += p.shapes_.size();
  }
  parts_ = 0;
}

void SplatLayer::triangle(Vec2 a, Vec2 b, Vec2 c, Color color) {
  // each edge as n·p + k, its distance inside (positive towards the third corner)
  const Vec2 corners[3] = {a, b, c};
  double lengths[3];
  for (int e = 0; e < 3; ++e)
    if ((lengths[e] = norm(corners[(e + 1) % 3] - corners[e])) == 0.0) return;
  float p[12];
  for (int e = 0; e < 3; ++e) {
    const Vec2 from = corners[e], to = corners[(e + 1) % 3], r = corners[(e + 2) % 3];
    const Vec2 d = to - from;
    const double length = lengths[e];
    Vec2 n{-d.y / length, d.x / length};
    if (dot(n, r - from) < 0) n = -1.0 * n;
    p[3 * e] = f(n.x);
    p[3 * e + 1] = f(n.y);
    p[3 * e + 2] = f(-dot(n, from));
    p[9 + e] = inverse(n.x);
  }
  place(Kind::triangle, color,
        Params{Params4{p[0], p[1], p[2], p[3]}, Params4{p[4], p[5], p[6], p[7]}, Params4{p[8], p[9], p[10], p[11]}},
        std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}));
}

void SplatLayer::fill_ring(Vec2 center, double outer, double inner, Color color) {
  // coverage follows the distance to the centre alone: 0 from half a pixel beyond the outer edge
  place(Kind::ring, color, Params{Params4{f(center.x), f(center.y), f(outer), f(inner)}, Params4{}, Params4{}},
        center.x - outer, center.y - outer, center.x + outer, center.y + outer,
        kReach + rounding_slack(std::max(std::fabs(center.x), std::fabs(center.y)) + outer));
}

void SplatLayer::disc(Vec2 center, double radius, Color color) {
  fill_ring(center, radius, 0.0, color);
}

void SplatLayer::circle(Vec2 center, double radius, double width, Color color) {
  fill_ring(center, radius + width / 2, std::max(0.0, radius - width / 2), color);
}

void SplatLayer::line(Vec2 a, Vec2 b, double width, Color color) {
  const Vec2 d = b - a;
  const double length = norm(d);
  if (length == 0.0) return;
  const Vec2 u = (1.0 / length) * d;
  const double half = width / 2;
  const Params p{Params4{f(a.x), f(a.y), f(u.x), f(u.y)}, Params4{f(half), f(length), inverse(u.x), inverse(-u.y)},
                 Params4{}};
  const double ex = std::fabs(u.y) * half, ey = std::fabs(u.x) * half;
  // coverage is 0 from half a pixel beyond the rectangle, across and along: the box of that
  // rectangle grown by half a pixel reaches (|u_x| + |u_y|) / 2 beyond this one on every side
  place(Kind::segment, color, p, std::min(a.x, b.x) - ex, std::min(a.y, b.y) - ey, std::max(a.x, b.x) + ex,
        std::max(a.y, b.y) + ey,
        0.5 * (std::fabs(u.x) + std::fabs(u.y)) +
            rounding_slack(std::max(std::fabs(a.x), std::fabs(a.y)) + length + half));
}

void SplatLayer::polyline(const std::vector<Vec2>& points, double width, Color color) {
  polyline_pieces(
      points, width, [&](Vec2 a, Vec2 b) { line(a, b, width, color); },
      [&](Vec2 c, double radius, double ring) { circle(c, radius, ring, color); });
}

void SplatLayer::arrow(Vec2 from, Vec2 to, double width, double head, Color color) {
  const auto pieces = arrow_pieces(from, to, head);
  if (!pieces) return;
  line(from, pieces->shaft_end, width, color);
  triangle(pieces->tip, pieces->left, pieces->right, color);
}

void SplatLayer::oriented_triangle(Vec2 c, double size, double angle, Color color) {
  const auto corners = oriented_triangle_corners(c, size, angle);
  triangle(corners[0], corners[1], corners[2], color);
}

void SplatLayer::glyph(Vec2 lo, Vec2 hi, Vec2 tex_lo, Vec2 tex_hi, Color color, const Font& font) {
  if (font_ && font_ != &font) throw std::invalid_argument("a SplatLayer's glyphs must all come from one font");
  font_ = &font;
  if (!(hi.x > lo.x && hi.y > lo.y)) return;
  // atlas texels at the pixel centre x: s = s0 + (x − x0)·ds, in texels (GL_LINEAR's centres at +0.5)
  const double aw = font.atlas_width(), ah = font.atlas_height();
  const double ds = (tex_hi.x - tex_lo.x) / (hi.x - lo.x) * aw, dt = (tex_hi.y - tex_lo.y) / (hi.y - lo.y) * ah;
  const Params p{Params4{f(lo.x), f(lo.y), f(hi.x), f(hi.y)}, Params4{f(tex_lo.x * aw), f(tex_lo.y * ah), f(ds), f(dt)},
                 Params4{}};
  // GL draws the pixels whose centres lie inside the quad: the box need not reach beyond it
  place(Kind::glyph, color, p, lo.x + kReach, lo.y + kReach, hi.x - kReach, hi.y - kReach);
}

void SplatLayer::draw(const DrawList& list, const Font& font) {
  for (const VectorItem& item : list.vector_items()) {
    if (const auto* t = std::get_if<TriangleItem>(&item)) triangle(t->a, t->b, t->c, t->color);
    if (const auto* d = std::get_if<DiscItem>(&item)) disc(d->center, d->radius, d->color);
    if (const auto* r = std::get_if<RingItem>(&item)) circle(r->center, r->radius, r->width, r->color);
    if (const auto* l = std::get_if<LineItem>(&item)) line(l->a, l->b, l->width, l->color);
    if (const auto* p = std::get_if<PolylineItem>(&item)) polyline(p->points, p->width, p->color);
    if (const auto* b = std::get_if<BandItem>(&item))
      for (std::size_t i = 0; i + 1 < b->lower.size(); ++i) {
        triangle(b->lower[i], b->upper[i], b->upper[i + 1], b->color);
        triangle(b->lower[i], b->upper[i + 1], b->lower[i + 1], b->color);
      }
    if (const auto* a = std::get_if<ArrowItem>(&item)) {
      line(a->from, a->shaft_end, a->width, a->color);
      triangle(a->tip, a->left, a->right, a->color);
    }
  }
  // the glyph quads: six vertices each, (x0, y0) first and (x1, y1) third (Font::draw)
  const auto& v = list.vertices();
  for (std::size_t i = 0; i + 5 < v.size();) {
    if (v[i].shape != static_cast<float>(swarmbox::Shape::glyph)) {
      ++i;
      continue;
    }
    const Vertex &a = v[i], &c = v[i + 2];
    glyph({a.x, a.y}, {c.x, c.y}, {a.p0, a.p1}, {c.p0, c.p1}, a.color, font);
    i += 6;
  }
}

void SplatLayer::draw_rows(int y0, int y1, const Shape* const* order, std::size_t count, const float* background,
                           std::uint8_t* target) {
  // the band in floats while it is drawn (premultiplied, 0..1), then rounded to bytes
  const auto w = static_cast<std::size_t>(width_);
  const Float4 clear =
      background ? Float4{background[0], background[1], background[2], background[3]} : Float4{0, 0, 0, 0};
  std::uint8_t* out = target + static_cast<std::size_t>(y0) * w * 4;
  const std::size_t pixels = w * static_cast<std::size_t>(y1 - y0);
  if (count == 0) {
    const std::uint8_t bytes[4] = {static_cast<std::uint8_t>(std::nearbyint(clear[0] * 255.0f)),
                                   static_cast<std::uint8_t>(std::nearbyint(clear[1] * 255.0f)),
                                   static_cast<std::uint8_t>(std::nearbyint(clear[2] * 255.0f)),
                                   static_cast<std::uint8_t>(std::nearbyint(clear[3] * 255.0f))};
    for (std::size_t i = 0; i < pixels; ++i) std::memcpy(out + 4 * i, bytes, 4);
    return;
  }
  const std::size_t stride = w + 4, plane = stride * static_cast<std::size_t>(y1 - y0);
  thread_local std::vector<float> band;
  band.resize(4 * plane);
  for (std::size_t ch = 0; ch < 4; ++ch)
    std::fill(band.begin() + static_cast<std::ptrdiff_t>(ch * plane),
              band.begin() + static_cast<std::ptrdiff_t>((ch + 1) * plane), clear[ch]);
  const std::uint8_t* atlas = font_ ? font_->atlas().data() : nullptr;
  const int atlas_w = font_ ? font_->atlas_width() : 0, atlas_h = font_ ? font_->atlas_height() : 0;
  for (std::size_t k = 0; k < count; ++k) {
    const Shape& s = *order[k];
    const int top = std::max<int>(y0, s.y0), bottom = std::min<int>(y1 - 1, s.y1);
    const float* p = s.p;
    const Float4 color = premultiplied({s.rgba[0], s.rgba[1], s.rgba[2], s.rgba[3]});
    // a small shape (a big swarm's glyphs and edges) is evaluated over its whole box row: cheaper
    // than narrowing the span, and the same bytes, since the narrowing, by its margin, skips only
    // pixels of zero coverage (blend4 leaves them as they are); its tests that skip a whole row
    // and are not conservative (flat_excludes, a ring's reach) are kept
    const bool small = s.x1 - s.x0 < kSmallBox;
    for (int y = top; y <= bottom; ++y) {
      float* row = band.data() + static_cast<std::size_t>(y - y0) * stride;
      const float py = static_cast<float>(y) + 0.5f;
      // the span of the row the shape may cover, within its box
      float lo = static_cast<float>(s.x0) + 0.5f, hi = static_cast<float>(s.x1) + 0.5f;
      switch (s.kind) {
        case Kind::triangle: {
          int first = s.x0, last = s.x1;
          if (!small) {
            for (int e = 0; e < 3; ++e) clip_span(p[3 * e + 1] * py + p[3 * e + 2], p[9 + e], -0.5f, 1e9f, lo, hi);
            pixel_span(lo, hi, first, last);
          } else if (flat_excludes(p[1] * py + p[2], p[9], -0.5f, 1e9f) ||
                     flat_excludes(p[4] * py + p[5], p[10], -0.5f, 1e9f) ||
                     flat_excludes(p[7] * py + p[8], p[11], -0.5f, 1e9f)) {
            break;
          }
          const Float4 lanes{0.5f, 1.5f, 2.5f, 3.5f};
          for (int x = first; x <= last; x += 4) {
            const Float4 px = lanes + static_cast<float>(x);
            const Float4 d =
                min4(min4(p[0] * px + p[1] * py + p[2], p[3] * px + p[4] * py + p[5]), p[6] * px + p[7] * py + p[8]);
            const Float4 c = cover4(d);
            blend4(row + x, plane, color, c, last - x + 1);
          }
          break;
        }
        case Kind::ring: {
          const float dy = py - p[1];
          const Float4 lanes{0.5f, 1.5f, 2.5f, 3.5f};
          auto span = [&](int from, int to) {
            for (int x = from; x <= to; x += 4) {
              const Float4 dx = (lanes + static_cast<float>(x)) - p[0];
              const Float4 r = sqrt4(dx * dx + dy * dy);
              const Float4 c = p[3] > 0.0f ? cover4(p[2] - r) * cover4(r - p[3]) : cover4(p[2] - r);
              blend4(row + x, plane, color, c, to - x + 1);
            }
          };
          const float reach = p[2] + 0.5f, w2 = reach * reach - dy * dy;
          if (w2 <= 0.0f) break;
          if (small) {
            span(s.x0, s.x1);
            break;
          }
          const float half_width = std::sqrt(w2);
          lo = std::max(lo, p[0] - half_width - 0.01f);
          hi = std::min(hi, p[0] + half_width + 0.01f);
          int first, last;
          pixel_span(lo, hi, first, last);
          // a ring's hole, where r < inner − 0.5 (no coverage), is skipped: two spans, not one
          int hole_first = last + 1, hole_last = last;
          const float hole = p[3] - 0.5f, h2 = hole * hole - dy * dy;
          if (hole > 0.0f && h2 > 0.0f) {
            const float h = std::sqrt(h2);
            pixel_span(std::max(p[0] - h + 0.01f, 0.5f), p[0] + h - 0.01f, hole_first, hole_last);
            if (hole_first > hole_last) hole_first = last + 1, hole_last = last;
          }
          span(first, std::min(last, hole_first - 1));
          span(std::max(first, hole_last + 1), last);
          break;
        }
        case Kind::glyph: {
          // the pixels whose centres lie in the quad, the atlas sampled bilinearly (GL_LINEAR)
          if (py < p[1] || py > p[3]) break;
          const float v = p[5] + (py - p[1]) * p[7] - 0.5f;
          const int v0 = static_cast<int>(std::floor(v));
          const float fv = v - static_cast<float>(v0);
          auto texel = [&](int u, int vv) {
            u = std::clamp(u, 0, atlas_w - 1);
            vv = std::clamp(vv, 0, atlas_h - 1);
            return static_cast<float>(atlas[static_cast<std::size_t>(vv) * atlas_w + u]);
          };
          for (int x = s.x0; x <= s.x1; ++x) {
            const float px = static_cast<float>(x) + 0.5f;
            if (px < p[0] || px > p[2]) continue;
            const float u = p[4] + (px - p[0]) * p[6] - 0.5f;
            const int u0 = static_cast<int>(std::floor(u));
            const float fu = u - static_cast<float>(u0);
            const float top_row = texel(u0, v0) + (texel(u0 + 1, v0) - texel(u0, v0)) * fu;
            const float bottom_row = texel(u0, v0 + 1) + (texel(u0 + 1, v0 + 1) - texel(u0, v0 + 1)) * fu;
            const float c = (top_row + (bottom_row - top_row) * fv) / 255.0f;
            if (c > 0.0f) blend1(row + x, plane, color, c);
          }
          break;
        }
        case Kind::segment: {
          // along = (q − a)·u, across = (q − a)·n with n = (−u_y, u_x), at pixel centre q
          const float ry = py - p[1];
          int first = s.x0, last = s.x1;
          if (!small) {
            clip_span(p[3] * ry - p[2] * p[0], p[6], -0.5f, p[5] + 0.5f, lo, hi);         // along
            clip_span(p[2] * ry + p[3] * p[0], p[7], -p[4] - 0.5f, p[4] + 0.5f, lo, hi);  // across
            pixel_span(lo, hi, first, last);
          } else if (flat_excludes(p[3] * ry - p[2] * p[0], p[6], -0.5f, p[5] + 0.5f) ||
                     flat_excludes(p[2] * ry + p[3] * p[0], p[7], -p[4] - 0.5f, p[4] + 0.5f)) {
            break;
          }
          // four pixels at a time: the same arithmetic as one at a time, in one register
          const Float4 lanes{0.5f, 1.5f, 2.5f, 3.5f};
          for (int x = first; x <= last; x += 4) {
            const Float4 rx = (lanes + static_cast<float>(x)) - p[0];
            const Float4 along = rx * p[2] + ry * p[3], across = ry * p[2] - rx * p[3];
            const Float4 c = cover4(p[4] - abs4(across)) * cover4(min4(along, p[5] - along));
            blend4(row + x, plane, color, c, last - x + 1);
          }
          break;
        }
      }
    }
  }
  // rounded to the nearest, saturated to 0..255, row by row
  for (std::size_t y = 0; y < static_cast<std::size_t>(y1 - y0); ++y) {
    const float* row = band.data() + y * stride;
    std::uint8_t* bytes = out + y * w * 4;
    std::size_t x = 0;
#if defined(__SSE2__)
    // four pixels at a time: each channel's four values, then interleaved to r, g, b, a per pixel
    const __m128 scale = _mm_set1_ps(255.0f);
    for (; x + 4 <= w; x += 4) {
      __m128i channel[4];
      for (std::size_t ch = 0; ch < 4; ++ch)
        channel[ch] = _mm_cvtps_epi32(_mm_mul_ps(_mm_loadu_ps(row + ch * plane + x), scale));
      const __m128i rg_lo = _mm_unpacklo_epi32(channel[0], channel[1]), rg_hi = _mm_unpackhi_epi32(channel[0], channel[1]);
      const __m128i ba_lo = _mm_unpacklo_epi32(channel[2], channel[3]), ba_hi = _mm_unpackhi_epi32(channel[2], channel[3]);
      const __m128i p0 = _mm_unpacklo_epi64(rg_lo, ba_lo), p1 = _mm_unpackhi_epi64(rg_lo, ba_lo);
      const __m128i p2 = _mm_unpacklo_epi64(rg_hi, ba_hi), p3 = _mm_unpackhi_epi64(rg_hi, ba_hi);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(bytes + 4 * x),
                       _mm_packus_epi16(_mm_packs_epi32(p0, p1), _mm_packs_epi32(p2, p3)));
    }
#endif
    for (; x < w; ++x)
      for (std::size_t ch = 0; ch < 4; ++ch)
        bytes[4 * x + ch] =
            static_cast<std::uint8_t>(std::clamp(std::nearbyint(row[ch * plane + x] * 255.0f), 0.0f, 255.0f));
  }
}

void SplatLayer::rasterize() {
  pixels_.resize(static_cast<std::size_t>(width_) * height_ * 4);
  rasterize_into(nullptr, pixels_.data());
}

void SplatLayer::rasterize(Color background, Image& out) {
  out.width = width_;
  out.height = height_;
  out.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  const float bg[4] = {background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f};
  rasterize_into(bg, out.rgba.data());
}

void SplatLayer::rasterize_into(const float* background, std::uint8_t* target) {
  const int bands = (height_ + kBandRows - 1) / kBandRows;
  // each band's shapes, in drawing order: a counting sort by band, each run counted and scattered
  // on its own (in parallel for a big frame: a 100,000-robot frame's 1.5 ms, alone on one core)
  close_run();
  const auto nb = static_cast<std::size_t>(bands), runs = runs_.size();
  bin_slots_.assign(runs * nb, 0);  // per run and band: its count, then where its shapes go
  const auto by_run = [&](auto&& work) {
    if (shapes() < kParallelBinningFrom || worker_threads() == 1)
      for (std::size_t r = 0; r < runs; ++r) work(r);
    else
      run_chunks(runs, work);
  };
  by_run([&](std::size_t r) {
    const Run& run = runs_[r];
    const ScratchVector<std::uint32_t>& rows = rows_of(run);
    std::uint32_t* count = bin_slots_.data() + r * nb;
    for (std::size_t i = run.begin; i < run.end; ++i)
      for (std::uint32_t b = first_band(rows[i]); b <= last_band(rows[i]); ++b) ++count[b];
  });
  band_start_.assign(nb + 1, 0);
  std::uint32_t at = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    band_start_[b] = at;
    for (std::size_t r = 0; r < runs; ++r) at += std::exchange(bin_slots_[r * nb + b], at);
  }
  band_start_[nb] = at;
  band_shapes_.resize(at);
  by_run([&](std::size_t r) {
    const Run& run = runs_[r];
    const Shapes& list = shapes_of(run);
    const ScratchVector<std::uint32_t>& rows = rows_of(run);
    std::uint32_t* next = bin_slots_.data() + r * nb;
    for (std::size_t i = run.begin; i < run.end; ++i)
      for (std::uint32_t b = first_band(rows[i]); b <= last_band(rows[i]); ++b) band_shapes_[next[b]++] = &list[i];
  });
  auto band = [&](std::size_t b) {
    const int y0 = static_cast<int>(b) * kBandRows;
    draw_rows(y0, std::min(height_, y0 + kBandRows), band_shapes_.data() + band_start_[b],
              band_start_[b + 1] - band_start_[b], background, target);
  };
  if (shapes() < 500 || worker_threads() == 1) {
    for (std::size_t b = 0; b < static_cast<std::size_t>(bands); ++b) band(b);
  } else {
    run_chunks(static_cast<std::size_t>(bands), band);
  }
}

}  // namespace swarmbox
