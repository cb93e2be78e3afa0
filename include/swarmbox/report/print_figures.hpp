#pragma once
// The report's figures drawn again for the size they print, as SVG: in the paper context (tick
// labels 7 pt), one column (3.35 in) or the page's width (6.86 in) by kind, vector in Chromium's
// PDF with real text. A run's figures come from running its world.yaml again, checked against the
// trajectory the run wrote; a sweep's from its folder (study.json, sweep.csv, its runs' folders).
#include <filesystem>
#include <map>
#include <string>

namespace swarmbox {

struct PrintSize {
  double width_in, height_in;
  bool full_width;  ///< across the page, not one of two abreast
};

/// The size a figure of this file name prints at in the report.
PrintSize print_size(const std::string& figure_file);

class PrintFigures {
 public:
  /// The figure `png` (a run's or a sweep's, by its path) drawn again as an SVG document; "" with
  /// `why` saying so when it cannot be (its law is not loaded here, the run is too long to run
  /// again, running its world again does not give the trajectory it wrote, or the folder has no
  /// such figure kind).
  std::string svg(const std::filesystem::path& png, std::string& why);

 private:
  struct Folder {
    std::map<std::string, std::string> svgs;  // file name → SVG
    std::string failed;                       // why none could be drawn
  };
  Folder& drawn(const std::filesystem::path& folder);
  std::map<std::filesystem::path, Folder> folders_;
};

}  // namespace swarmbox
