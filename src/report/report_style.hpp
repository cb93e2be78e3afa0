#pragma once
// The report's stylesheet: A4 print (two figures abreast, page numbers and the footer in the page
// margins, the appendix in two columns) and a readable screen page.
#include <string>

namespace swarmbox {

/// The CSS, with `footer` (swarmbox's version, the date, the course) in every page's margin.
std::string report_stylesheet(const std::string& footer);

}  // namespace swarmbox
