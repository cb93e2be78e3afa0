#pragma once
// An RGBA image in memory, rows top to bottom, and its PNG encoding (stb_image_write).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "swarmbox/render/color.hpp"

namespace swarmbox {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< width·height·4 bytes, row 0 at the top
  /// the resolution its PNG states (pHYs): matplotlib's default 100 dpi, so that a 1280×720 figure
  /// lands in a document 12.8 × 7.2 in wide rather than at whatever the reader assumes
  double dpi = 100.0;

  Image() = default;
  Image(int w, int h, Color fill = colors::white);
  Color at(int x, int y) const;
};

/// fast: zlib level 1, for frames by the hundred; small: level 6, for figures kept and shared.
enum class PngCompression { fast, small };

/// PNG bytes of the image (stb_image_write, compressed by zlib), with its dpi as a pHYs chunk.
std::string encode_png(const Image& image, PngCompression compression = PngCompression::fast);

/// Writes the PNG atomically (temporary file, then rename).
void write_png(const std::filesystem::path& file, const Image& image,
               PngCompression compression = PngCompression::fast);

/// Reads a PNG (for tests and tools); throws std::runtime_error when it cannot.
Image read_png(const std::filesystem::path& file);

}  // namespace swarmbox
