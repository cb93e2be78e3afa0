#pragma once
// Figures as PDF, for papers (pdfLaTeX includes PDF, not SVG): the same vector items as
// svg_document, drawn by Cairo (Debian's libcairo2) on a one-page PDF of the figure's size in
// inches, text in DejaVu Sans embedded as a subset.
#include <string>

#include "swarmbox/render/draw_list.hpp"

namespace swarmbox {

/// The PDF bytes of the list drawn at width × height pixels of `dpi` (its page width/dpi inches
/// wide). Its creation date is left out, so the same list gives the same bytes. Throws
/// std::logic_error when the list did not keep its vector items, std::runtime_error when Cairo fails.
std::string pdf_document(const DrawList& list, int width, int height, Color background, double dpi);

}  // namespace swarmbox
