#include "swarmbox/render/font.hpp"

#include <stb/stb_rect_pack.h>
#include <stb/stb_truetype.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace swarmbox {
namespace {

constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr int kAtlasSize = 1024;

// Unicode ranges the figures use: ASCII, Latin-1 (°, ², ·), Greek (θ, ω, α, β, ρ, λ), dashes,
// super- and subscripts (10⁻³, λ₂), and mathematical operators (∇, −).
struct Range {
  int first, count;
};
constexpr Range kRanges[] = {{32, 95}, {160, 96}, {0x391, 57}, {0x2010, 24}, {0x2070, 32}, {0x2200, 32}};

std::vector<std::uint32_t> decode_utf8(const std::string& s) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : 3;
    std::uint32_t cp = extra == 0 ? c : extra == 1 ? (c & 0x1F) : extra == 2 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; k <= extra && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

}  // namespace

struct Font::Impl {
  std::string ttf;
  stbtt_fontinfo info{};
  // per size: per range: packed chars
  std::vector<std::vector<std::vector<stbtt_packedchar>>> packed;

  const stbtt_packedchar* find(std::size_t size_index, std::uint32_t cp, int* index_in_range,
                               std::size_t* range) const {
    for (std::size_t r = 0; r < std::size(kRanges); ++r) {
      const int k = static_cast<int>(cp) - kRanges[r].first;
      if (k >= 0 && k < kRanges[r].count) {
        *index_in_range = k;
        *range = r;
        return &packed[size_index][r][static_cast<std::size_t>(k)];
      }
    }
    return nullptr;
  }
};

const Font& Font::standard() {
  static const Font font(kDefaultFont);
  return font;
}

Font::Font(const std::string& ttf_file) : impl_(std::make_unique<Impl>()) {
  std::ifstream in(ttf_file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open the font " + ttf_file + " (Debian package fonts-dejavu-core)");
  impl_->ttf.assign(std::istreambuf_iterator<char>(in), {});
  const auto* data = reinterpret_cast<const unsigned char*>(impl_->ttf.data());
  if (!stbtt_InitFont(&impl_->info, data, stbtt_GetFontOffsetForIndex(data, 0)))
    throw std::runtime_error("cannot read the font " + ttf_file);

  atlas_width_ = atlas_height_ = kAtlasSize;
  atlas_.assign(static_cast<std::size_t>(kAtlasSize) * kAtlasSize, 0);
  stbtt_pack_context pack;
  stbtt_PackBegin(&pack, atlas_.data(), kAtlasSize, kAtlasSize, 0, 1, nullptr);
  stbtt_PackSetOversampling(&pack, 2, 2);  // sub-pixel placement, smooth at small sizes
  impl_->packed.resize(std::size(kSizes));
  for (std::size_t s = 0; s < std::size(kSizes); ++s) {
    impl_->packed[s].resize(std::size(kRanges));
    for (std::size_t r = 0; r < std::size(kRanges); ++r) {
      impl_->packed[s][r].resize(static_cast<std::size_t>(kRanges[r].count));
      if (!stbtt_PackFontRange(&pack, data, 0, kSizes[s], kRanges[r].first, kRanges[r].count,
                               impl_->packed[s][r].data()))
        throw std::runtime_error("the font atlas is too small");
    }
  }
  stbtt_PackEnd(&pack);
}

Font::~Font() = default;

namespace {
std::size_t nearest_size(float size) {
  std::size_t best = 0;
  for (std::size_t s = 1; s < std::size(Font::kSizes); ++s)
    if (std::abs(Font::kSizes[s] - size) < std::abs(Font::kSizes[best] - size)) best = s;
  return best;
}
}  // namespace

double Font::em(float size) const {
  const float px = kSizes[nearest_size(size)];
  return stbtt_ScaleForPixelHeight(&impl_->info, px) / stbtt_ScaleForMappingEmToPixels(&impl_->info, 1.0f);
}

double Font::width(const std::string& text, float size) const {
  const std::size_t si = nearest_size(size);
  double w = 0.0;
  for (std::uint32_t cp : decode_utf8(text)) {
    int k = 0;
    std::size_t r = 0;
    if (const stbtt_packedchar* pc = impl_->find(si, cp, &k, &r)) w += pc->xadvance;
  }
  return w;
}

void Font::draw(DrawList& list, const std::string& text, Vec2 at, float size, Color color, Align align,
                VAlign valign) const {
  const std::size_t si = nearest_size(size);
  const float px = kSizes[si];
  if (list.keeps_vector()) list.record_text({text, at, px, em(px), color, align, valign, false});
  // a list drawn s times finer samples a larger size's glyphs (2× oversampled: crisp up to twice
  // their size), scaled to this one: the same layout, finer pixels
  const double device = px * list.device_scale();
  std::size_t source = si;
  while (source + 1 < std::size(kSizes) && 2.0 * kSizes[source] < device) ++source;
  const double shrink = px / kSizes[source];
  const double w = width(text, px);
  const Vec2 origin{at.x - (align == Align::center ? w / 2 : align == Align::right ? w : 0.0),
                    at.y + baseline_offset(valign, px)};
  float x = 0, y = 0;
  const auto place = [&](float qx, float qy) { return origin + shrink * Vec2{qx, qy}; };
  for (std::uint32_t cp : decode_utf8(text)) {
    int k = 0;
    std::size_t r = 0;
    const stbtt_packedchar* pc = impl_->find(source, cp, &k, &r);
    if (!pc) continue;
    stbtt_aligned_quad q;
    stbtt_GetPackedQuad(impl_->packed[source][r].data(), atlas_width_, atlas_height_, k, &x, &y, &q, 0);
    list.glyph_quad(place(q.x0, q.y0), place(q.x1, q.y0), place(q.x1, q.y1), place(q.x0, q.y1), {q.s0, q.t0},
                    {q.s1, q.t0}, {q.s1, q.t1}, {q.s0, q.t1}, color);
  }
}

void Font::draw_vertical(DrawList& list, const std::string& text, Vec2 at, float size, Color color) const {
  // lay the text out horizontally around the origin, then turn each glyph quad by −90°
  if (list.keeps_vector())
    list.record_text({text, at, kSizes[nearest_size(size)], em(size), color, Align::center, VAlign::middle, true});
  const FigureScale same(list.device_scale());  // the glyphs the list's resolution needs
  DrawList flat;
  draw(flat, text, {0, 0}, size, color, Align::center, VAlign::middle);
  const auto& v = flat.vertices();
  for (std::size_t i = 0; i + 5 < v.size(); i += 6) {
    // corners: v[i] = (x0, y0), v[i+1] = (x1, y0), v[i+2] = (x1, y1), v[i+5] = (x0, y1); (x, y) → (y, −x)
    auto turn = [&](const Vertex& p) { return Vec2{at.x + p.y, at.y - p.x}; };
    const Vertex &a = v[i], &b = v[i + 1], &c = v[i + 2], &d = v[i + 5];
    list.glyph_quad(turn(a), turn(b), turn(c), turn(d), {a.p0, a.p1}, {b.p0, b.p1}, {c.p0, c.p1}, {d.p0, d.p1}, color);
  }
}

}  // namespace swarmbox
