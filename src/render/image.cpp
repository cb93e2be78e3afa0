#include "swarmbox/render/image.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <zlib.h>

#include <cmath>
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

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

// A pHYs chunk (pixels per metre, both axes) to go right after IHDR, which PNG allows before IDAT.
std::string resolution_chunk(double dpi) {
  const auto per_metre = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  std::string chunk;
  put_u32(chunk, 9);
  std::string body = "pHYs";
  put_u32(body, per_metre);
  put_u32(body, per_metre);
  body.push_back(1);  // the unit is the metre
  chunk += body;
  put_u32(chunk, static_cast<std::uint32_t>(
                     crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
  return chunk;
}

constexpr std::size_t kAfterHeader = 8 + 25;  // the signature, then IHDR (length, type, 13 bytes, CRC)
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
  if (image.dpi > 0.0) bytes.insert(kAfterHeader, resolution_chunk(image.dpi));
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
