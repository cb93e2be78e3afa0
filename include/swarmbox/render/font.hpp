#pragma once
// Text with a real font: DejaVu Sans (fonts-dejavu-core) packed by stb_truetype into one
// single-channel atlas at a few pixel sizes, oversampled for smooth edges. Text becomes textured
// quads in a DrawList; the canvas samples the atlas. A list that keeps its vector items also gets
// the text itself (Align and VAlign are in vector_items.hpp).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarmbox/render/draw_list.hpp"

namespace swarmbox {

class Font {
 public:
  /// The default font (DejaVu Sans); throws std::runtime_error naming the file when it is missing.
  static const Font& standard();
  explicit Font(const std::string& ttf_file);
  ~Font();

  /// Pixel sizes packed in the atlas; other sizes use the nearest.
  static constexpr float kSizes[] = {13.0f, 15.0f, 17.0f, 20.0f, 26.0f};

  /// The em square in pixels at a size (sizes here span descent to ascent, about 1.16 em for DejaVu).
  double em(float size) const;
  /// Width of a UTF-8 string in pixels at the given size.
  double width(const std::string& text, float size) const;
  /// Adds the text to the list, anchored at `at` according to the alignment.
  void draw(DrawList& list, const std::string& text, Vec2 at, float size, Color color, Align align = Align::left,
            VAlign valign = VAlign::baseline) const;
  /// The same, rotated a quarter turn counter-clockwise (for a vertical axis title), centred on `at`.
  void draw_vertical(DrawList& list, const std::string& text, Vec2 at, float size, Color color) const;

  int atlas_width() const { return atlas_width_; }
  int atlas_height() const { return atlas_height_; }
  const std::vector<std::uint8_t>& atlas() const { return atlas_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int atlas_width_ = 0, atlas_height_ = 0;
  std::vector<std::uint8_t> atlas_;
};

}  // namespace swarmbox
