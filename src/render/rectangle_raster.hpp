#pragma once
// Colour-map and gradient rectangles as pixels, coloured as the canvas's fragment shader colours
// them: values interpolated over the same two triangles per rectangle, viridis, the same bands.
// SVG has no per-corner colours, so svg.cpp embeds these as an image.
#include <vector>

#include "swarmbox/render/image.hpp"
#include "swarmbox/render/vector_items.hpp"

namespace swarmbox {

/// Pixels of some rectangles, placed with their top-left corner at (x, y) of the picture.
struct RasterPatch {
  int x = 0, y = 0;
  Image image;  ///< transparent where no rectangle covers a pixel's centre
};

/// Viridis (matplotlib's values at 9 points, linearly interpolated, as in the shader) of t in [0, 1].
Color viridis(double t);

/// Rasterizes the rectangles (each a ColormapItem or a RectangleItem), later ones over earlier
/// ones, into the smallest patch of whole pixels that holds them all.
RasterPatch rasterize_rectangles(const std::vector<const VectorItem*>& rectangles);

}  // namespace swarmbox
