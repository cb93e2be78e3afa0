#include "swarmbox/study/compare.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/compare_figures.hpp"

namespace swarmbox {
namespace fs = std::filesystem;

std::vector<std::string> default_labels(const std::vector<RunOnDisk>& runs) {
  std::vector<std::string> labels;
  const bool laws_differ = comparison_kind(runs) == "mixed";
  for (const RunOnDisk& r : runs) {
    const fs::path name = r.folder.lexically_normal().filename();
    labels.push_back(name.empty() ? r.folder.lexically_normal().parent_path().filename().string() : name.string());
    if (laws_differ) labels.back() += " (" + driver_of(r) + ")";  // each legend entry names its law
  }
  return labels;
}

std::vector<std::string> parse_labels(const std::string& text, std::size_t runs) {
  std::vector<std::string> labels;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    labels.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (labels.size() != runs)
    throw std::invalid_argument("--labels " + text + ": " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(runs) + " runs");
  return labels;
}

std::vector<fs::path> write_comparison(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels,
                                       const fs::path& folder, const CompareOptions& options, CancelFlag cancel) {
  std::string subtitle = options.subtitle;
  if (subtitle.empty()) {
    const std::string kind = comparison_kind(runs);
    if (kind != "mixed") {
      subtitle = std::to_string(runs.size()) + (runs.size() == 1 ? " run of " : " runs of ") + kind;
    } else {
      subtitle = std::to_string(runs.size()) + " runs of";
      for (std::size_t r = 0; r < runs.size(); ++r) subtitle += (r ? ", " : " ") + driver_of(runs[r]);
      if (shared_analysis(runs).empty()) subtitle += " (no analysis in common: trajectories, positions and velocities)";
    }
  }
  // laid out for the size in inches, drawn at the pixels (output_options.hpp)
  const double scale = figure_scale(options.width, options.height, options.dpi, options.font_scale);
  const FigureScale drawn_finer(scale);
  const auto [width, height] = layout_size(options.width, options.height, scale);
  const std::vector<Figure> figures = compare_figures(runs, labels, width, height, subtitle);
  // small multiples are taller than the rest: one canvas per height
  std::map<int, std::unique_ptr<Canvas>> canvases;
  std::vector<fs::path> written;
  for (const Figure& f : figures) {
    cancel.check();
    const int h = f.height > 0 ? static_cast<int>(std::lround(f.height * scale)) : options.height;
    auto& canvas = canvases[h];
    if (!canvas) canvas = make_canvas(options.width, h);
    for (const fs::path& p : write_figures({f}, folder, *canvas, cancel, options.svg, options.dpi, options.pdf))
      written.push_back(p);
  }
  return written;
}

Json comparison_json(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels) {
  Json list = Json::array();
  for (std::size_t r = 0; r < runs.size(); ++r) {
    Json entry{{"label", labels[r]},
               {"folder", runs[r].folder.string()},
               {"controller", driver_of(runs[r])},
               {"world", runs[r].world.name},
               {"robots", runs[r].world.robots.size()}};
    for (const char* key : {"collisions", "min_clearance", "consensus", "flocking", "goal", "metrics"})
      if (runs[r].summary.contains(key)) entry[key] = runs[r].summary[key];
    list.push_back(std::move(entry));
  }
  return Json{{"comparison", {{"kind", comparison_kind(runs)}, {"runs", std::move(list)}}}};
}

}  // namespace swarmbox
