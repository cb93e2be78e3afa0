#pragma once
// A report's PDF: its HTML page printed by headless Chromium (Debian `chromium`), which lays out
// the page's own @page rules (A4, margins, the footer with page numbers) and renders its MathML.
#include <filesystem>
#include <string>

#include "swarmbox/cancel.hpp"

namespace swarmbox {

/// $SWARMBOX_CHROMIUM when set, else chromium, chromium-browser or google-chrome on PATH; "" if none.
std::string find_chromium();

/// Prints `html` (a self-contained page) to `pdf`. `scratch` is a private folder Chromium may
/// use for its profile. Throws std::runtime_error, with Chromium's last lines of output, when it
/// cannot start, fails, writes something that is not a whole PDF, or runs past `timeout_s`. When
/// `cancel` is raised, Chromium and its helpers are stopped and RunCancelled is thrown.
void print_pdf(const std::string& chromium, const std::filesystem::path& html, const std::filesystem::path& pdf,
               const std::filesystem::path& scratch, double timeout_s = 180.0, CancelFlag cancel = {});

}  // namespace swarmbox
