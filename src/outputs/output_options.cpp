#include "swarmbox/outputs/output_options.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace swarmbox {

void set_trajectory_formats(OutputOptions& o, const std::string& formats) {
  o.csv = o.hdf5 = false;
  std::size_t from = 0;
  do {
    const std::size_t comma = std::min(formats.find(',', from), formats.size());
    const std::string name = formats.substr(from, comma - from);
    if (name == "csv") o.csv = true;
    else if (name == "hdf5" || name == "h5") o.hdf5 = true;
    else throw std::invalid_argument("trajectory format '" + name + "': the formats are csv and hdf5 (or csv,hdf5)");
    from = comma + 1;
  } while (from <= formats.size());
}

std::int64_t csv_stride(const World& world, std::int64_t every) {
  if (every < 0) throw std::invalid_argument("every must be ≥ 1 (or 0 for the default), got " + std::to_string(every));
  if (every > 0) return every;
  // a swarm's every step would be gigabytes of text: thin it to stay under kMaxCsvRows rows
  const auto robots = static_cast<std::int64_t>(world.robots.size());
  return std::max<std::int64_t>(1, (robots * (world.time.steps + 1) + kMaxCsvRows - 1) / kMaxCsvRows);
}

std::string csv_stride_note(const World& world, std::int64_t every) {
  const std::int64_t k = csv_stride(world, every);
  if (every != 0 || k == 1) return "";
  return "trajectory.csv records one step in " + std::to_string(k) + " (" + std::to_string(world.robots.size()) +
         " robots); --every 1 records them all";
}

std::pair<int, int> layout_size(int width, int height, double scale) {
  return {static_cast<int>(std::lround(width / scale)), static_cast<int>(std::lround(height / scale))};
}

double context_scale(const std::string& context) {
  // the smallest text figures draw is 13 px (font.hpp's smallest size): 7 pt at 100 dpi
  if (context == "paper") return 7.0 / (13.0 * 72.0 / 100.0);
  if (context == "notebook") return 1.0;
  if (context == "talk") return 1.5;
  throw std::invalid_argument("--context must be paper, notebook or talk, got '" + context + "'");
}

double figure_scale(const OutputOptions& o) {
  return figure_scale(o.width, o.height, o.dpi, o.font_scale);
}

double figure_scale(int width, int height, double dpi, double font_scale) {
  if (!(dpi >= 10.0 && dpi <= 2400.0)) throw std::invalid_argument("dpi must be from 10 to 2400");
  // --font-scale (0.25 to 8) times the context's (context_scale)
  if (!(font_scale >= 0.125 && font_scale <= 12.0)) throw std::invalid_argument("font scale must be from 0.25 to 8");
  const double scale = dpi / 100.0 * font_scale;
  // the layout room a figure needs, titles, ticks and labels around a plot box: a scale above 1
  // may not take it under 320 × 180 (a figure of fewer pixels keeps its own at scale 1)
  if (scale > 1.0 && (width / scale < std::min(320, width) || height / scale < std::min(180, height))) {
    std::ostringstream why;
    why << "a " << width << "x" << height << " figure at " << dpi << " dpi" << (font_scale != 1.0 ? " and font scale " : "");
    if (font_scale != 1.0) why << font_scale;
    why << " is too small for its text: make it at least " << static_cast<int>(std::ceil(320.0 * scale)) << "x"
        << static_cast<int>(std::ceil(180.0 * scale)) << " pixels, or lower the dpi";
    throw std::invalid_argument(why.str());
  }
  return scale;
}

}  // namespace swarmbox
