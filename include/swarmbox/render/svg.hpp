#pragma once
// Figures as SVG: a DrawList's vector items (vector_items.hpp) written as a standalone SVG 1.1
// document, in the same pixel coordinates as the PNG the canvas renders from the same list.
#include <string>

#include "swarmbox/render/draw_list.hpp"

namespace swarmbox {

/// The document: viewBox 0 0 width height, the background, then one element per item in drawing
/// order (lines and polylines with flat ends and round joins as the canvas draws them, discs and
/// rings as <circle>, text as <text> in DejaVu Sans anchored as Font::draw anchors it, runs of
/// colour-map and gradient rectangles as one embedded PNG <image>). Opacity is kept; numbers have
/// at most two decimals, so the same list gives the same bytes. Throws std::logic_error when the
/// list has triangles but did not keep its vector items (DrawList::keep_vector).
std::string svg_document(const DrawList& list, int width, int height, Color background);

}  // namespace swarmbox
