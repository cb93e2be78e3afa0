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

  Image() = default;
  Image(int w, int h, Color fill = colors::white);
  Color at(int x, int y) const;
};

/// PNG bytes of the image (stb, with its fastest settings: see image.cpp).
std::string encode_png(const Image& image);

/// Writes the PNG atomically (temporary file, then rename).
void write_png(const std::filesystem::path& file, const Image& image);

/// Reads a PNG (for tests and tools); throws std::runtime_error when it cannot.
Image read_png(const std::filesystem::path& file);

}  // namespace swarmbox
