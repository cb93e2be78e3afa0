#include "swarmbox/render/filmstrip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "swarmbox/render/color.hpp"
#include "swarmbox/render/font.hpp"
#include "swarmbox/render/splat_layer.hpp"

namespace swarmbox {
namespace {

constexpr int kColumns = 3;
constexpr int kGap = 10;      // pixels between frames and around them
constexpr int kLabel = 30;    // the band above each frame holding its time
constexpr int kMinThumbnail = 8;

// An area-averaged reduction (each output pixel the mean of the input pixels it covers).
Image reduced(const Image& in, int w, int h) {
  Image out(w, h);
  const double sx = static_cast<double>(in.width) / w, sy = static_cast<double>(in.height) / h;
  for (int y = 0; y < h; ++y) {
    const int y0 = static_cast<int>(y * sy), y1 = std::max(y0 + 1, static_cast<int>((y + 1) * sy));
    for (int x = 0; x < w; ++x) {
      const int x0 = static_cast<int>(x * sx), x1 = std::max(x0 + 1, static_cast<int>((x + 1) * sx));
      double sum[4] = {0, 0, 0, 0};
      for (int yy = y0; yy < std::min(y1, in.height); ++yy)
        for (int xx = x0; xx < std::min(x1, in.width); ++xx)
          for (int c = 0; c < 4; ++c) sum[c] += in.rgba[(static_cast<std::size_t>(yy) * in.width + xx) * 4 + c];
      const double n = static_cast<double>((std::min(y1, in.height) - y0) * (std::min(x1, in.width) - x0));
      for (int c = 0; c < 4; ++c)
        out.rgba[(static_cast<std::size_t>(y) * w + x) * 4 + c] = static_cast<std::uint8_t>(std::lround(sum[c] / n));
    }
  }
  return out;
}

}  // namespace

Filmstrip::Filmstrip(std::size_t frame_count, int width, int height) : width_(width) {
  const std::size_t n = std::min(kFrames, frame_count);
  for (std::size_t k = 0; k < n; ++k)
    chosen_.push_back(n == 1 ? 0 : (k * (frame_count - 1) + (n - 1) / 2) / (n - 1));
  thumb_width_ = (width - (kColumns + 1) * kGap) / kColumns;
  thumb_height_ = std::max(1, static_cast<int>(std::lround(static_cast<double>(thumb_width_) * height / width)));
}

bool Filmstrip::wants(std::size_t j) const {
  if (thumb_width_ < kMinThumbnail) return false;  // frames too small to reduce
  return std::binary_search(chosen_.begin(), chosen_.end(), j);
}

void Filmstrip::add(std::size_t, double t, const Image& frame) {
  kept_.push_back({t, reduced(frame, thumb_width_, thumb_height_)});
}

Image Filmstrip::compose() const {
  const int rows = static_cast<int>((kept_.size() + kColumns - 1) / kColumns);
  const int height = rows * (kLabel + thumb_height_) + (rows + 1) * kGap;
  Image strip(width_, height + (height % 2), colors::white);  // even, as every picture of a run
  DrawList text;
  text.keep_vector(true);
  for (std::size_t k = 0; k < kept_.size(); ++k) {
    const int col = static_cast<int>(k % kColumns), row = static_cast<int>(k / kColumns);
    const int x0 = kGap + col * (thumb_width_ + kGap);
    const int y0 = kGap + row * (kLabel + thumb_height_ + kGap) + kLabel;
    const Image& t = kept_[k].thumbnail;
    for (int y = 0; y < t.height; ++y)
      std::copy_n(&t.rgba[static_cast<std::size_t>(y) * t.width * 4], static_cast<std::size_t>(t.width) * 4,
                  &strip.rgba[(static_cast<std::size_t>(y0 + y) * strip.width + x0) * 4]);
    // a hairline round each frame: white frames on a white page need their edges
    const auto grey = [&](int x, int y) {
      std::uint8_t* px = &strip.rgba[(static_cast<std::size_t>(y) * strip.width + x) * 4];
      px[0] = px[1] = px[2] = 170;
      px[3] = 255;
    };
    for (int x = x0 - 1; x <= x0 + t.width; ++x) grey(x, y0 - 1), grey(x, y0 + t.height);
    for (int y = y0 - 1; y <= y0 + t.height; ++y) grey(x0 - 1, y), grey(x0 + t.width, y);
    char label[48];
    std::snprintf(label, sizeof label, kept_[k].time < 1000 ? "t = %.3g s" : "t = %.0f s", kept_[k].time);
    const float size = std::clamp(static_cast<float>(width_) / 64.0f, 13.0f, 26.0f);  // 20 px on a 1280 px strip
    Font::standard().draw(text, label, {static_cast<double>(x0), static_cast<double>(y0 - 8)}, size, colors::text);
  }
  // the times drawn over the strip as the frames' own text is (splat_layer.hpp)
  SplatLayer layer;
  layer.reset(strip.width, strip.height);
  layer.draw(text, Font::standard());
  layer.rasterize();
  const std::vector<std::uint8_t>& over = layer.pixels();  // premultiplied
  for (std::size_t i = 0; i + 3 < strip.rgba.size(); i += 4) {
    const double a = over[i + 3] / 255.0;
    for (int c = 0; c < 3; ++c)
      strip.rgba[i + c] = static_cast<std::uint8_t>(std::lround(over[i + c] + strip.rgba[i + c] * (1.0 - a)));
  }
  return strip;
}

}  // namespace swarmbox
