#pragma once
// Where draw lists become pixels. The only implementation is OpenGL 3.3 core on OSMesa (llvmpipe:
// no display, no GPU), kept behind this interface because newer Mesa releases drop OSMesa and an EGL
// path may be needed one day.
#include <memory>
#include <string>

#include "swarmbox/render/draw_list.hpp"
#include "swarmbox/render/font.hpp"
#include "swarmbox/render/image.hpp"

namespace swarmbox {

class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  /// Rasterizes the list over the background, anti-aliased, and returns the image (rows top-down).
  virtual void render(const DrawList& list, Color background, Image& out) = 0;
  /// What renders: e.g. "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe, 4× MSAA".
  virtual std::string description() const = 0;
};

/// An off-screen canvas of the given size whose text quads sample `font`'s atlas.
/// Throws std::runtime_error when no OpenGL context can be made.
std::unique_ptr<Canvas> make_canvas(int width, int height, const Font& font = Font::standard());

}  // namespace swarmbox
