#include "swarmbox/render/image.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <stdexcept>

#include "swarmbox/outputs/atomic_file.hpp"

namespace swarmbox {

extern thread_local int png_zlib_level;  // stb_implementation.cpp

Image::Image(int w, int h, Color fill) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4) {
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = fill.r;
    rgba[i + 1] = fill.g;
    rgba[i + 2] = fill.b;
    rgba[i + 3] = fill.a;
  }
}

Color Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

namespace {
void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}
}  // namespace

std::string encode_png(const Image& image, PngCompression compression) {
  std::string bytes;
  // stb reads a global for the row filter: set once, thread-safely, before the first encoding. No
  // filter: for flat-coloured pictures it is both the fastest and, with zlib, about the smallest.
  static const bool configured = (stbi_write_force_png_filter = 0, true);
  (void)configured;
  png_zlib_level = compression == PngCompression::fast ? 1 : 6;
  if (!stbi_write_png_to_func(append_bytes, &bytes, image.width, image.height, 4, image.rgba.data(), image.width * 4))
    throw std::runtime_error("PNG encoding failed");
  return bytes;
}

void write_png(const std::filesystem::path& file, const Image& image, PngCompression compression) {
  write_file_atomically(file, encode_png(image, compression));
}

Image read_png(const std::filesystem::path& file) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(file.string().c_str(), &w, &h, &channels, 4);
  if (!data) throw std::runtime_error("cannot read PNG " + file.string() + ": " + stbi_failure_reason());
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return image;
}

}  // namespace swarmbox
