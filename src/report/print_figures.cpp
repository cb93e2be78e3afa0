#include "swarmbox/report/print_figures.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/render/color.hpp"
#include "swarmbox/render/compare_figures.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/render/svg.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/study/run_folder.hpp"
#include "swarmbox/study/study.hpp"
#include "swarmbox/study/study_journal.hpp"
#include "swarmbox/study/study_outputs.hpp"
#include "swarmbox/world_files/text_file.hpp"
#include "swarmbox/world_files/world_loader.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

// A4's text width is two of these abreast and the gap between (report_style.cpp)
constexpr double kColumn = 3.35, kPage = 6.86;
constexpr double kColumnHeight = 2.05, kPageHeight = 2.4;
// a run is run again when its robots × steps are at most this (the lab's are a few hundred thousand)
constexpr double kMaxRerun = 2e7;
// the SVGs' embedded rasters (a field's colour bands) at about 300 dpi on paper
constexpr double kRasterDpi = 300;

// The layout size a figure of these inches takes in the paper context.
std::pair<int, int> layout_of(const PrintSize& size) {
  const double per_inch = 100.0 / context_scale("paper");
  return {static_cast<int>(std::lround(size.width_in * per_inch)), static_cast<int>(std::lround(size.height_in * per_inch))};
}

// Each figure drawn at the size its kind prints at, as SVG, into `out`.
template <class Draw>
void draw_at_print_sizes(std::map<std::string, std::string>& out, Draw draw) {
  for (const bool full : {false, true}) {
    const PrintSize size = full ? PrintSize{kPage, kPageHeight, true} : PrintSize{kColumn, kColumnHeight, false};
    const auto [w, h] = layout_of(size);
    const double scale = kRasterDpi * context_scale("paper") / 100.0;
    const FigureScale finer(scale);
    const auto device = [scale](int px) { return static_cast<int>(std::lround(px * scale)); };
    for (const Figure& f : draw(w, h))
      if (print_size(f.file).full_width == full)
        out[f.file] = svg_document(f.list, device(w), device(f.height > 0 ? f.height : h), colors::background);
  }
}

// The run's world run again, its figures drawn; throws std::runtime_error saying why it cannot be.
std::map<std::string, std::string> redraw_run(const fs::path& folder) {
  const World world = load_world((folder / "world.yaml").string());
  const double work = static_cast<double>(world.robots.size()) * std::ceil(world.time.duration / world.time.dt);
  if (work > kMaxRerun)
    throw std::runtime_error("its " + std::to_string(world.robots.size()) +
                             " robots over its steps are too long a run to run again for the report");
  Record record(world);
  RunOptions options;
  options.observers.push_back(&record);
  const RunResult result = simulate(world, options);
  // what the run wrote: the figures are of it only if its last positions come out again
  const RunOnDisk disk = read_run_folder(folder, 2);
  const std::size_t n = record.robots();
  if (disk.record.robots() != n || disk.record.samples() == 0 || record.samples() == 0)
    throw std::runtime_error("running its world again gives other robots than its trajectory has");
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = record.at(record.samples() - 1, i), b = disk.record.at(disk.record.samples() - 1, i);
    const double dx = static_cast<double>(record.x[a]) - static_cast<double>(disk.record.x[b]);
    const double dy = static_cast<double>(record.y[a]) - static_cast<double>(disk.record.y[b]);
    if (!(std::hypot(dx, dy) <= 1e-9 * (1.0 + std::hypot(static_cast<double>(disk.record.x[b]), static_cast<double>(disk.record.y[b])))))
      throw std::runtime_error("running its world again does not end where its trajectory does (robot " +
                               std::to_string(i) + ")");
  }
  std::map<std::string, std::string> svgs;
  draw_at_print_sizes(svgs, [&](int w, int h) { return all_figures(world, record, result, w, h); });
  return svgs;
}

// The sweep's own figures (sweep.png, sweep_heatmap.png) and its runs drawn together (compare_*).
std::map<std::string, std::string> redraw_sweep(const fs::path& folder) {
  const fs::path file = folder / "study.json";
  const Study study = Study::from_description(Json::parse(read_text_file(file, std::size_t{64} << 20, "the study's description")), file);
  const std::vector<StudyRow> rows = read_study_folder(study, folder);
  const std::vector<GridPointStats> stats = grid_statistics(study, rows);
  std::vector<RunOnDisk> runs;
  std::vector<std::string> labels;
  bool folders = !rows.empty();
  for (const StudyRow& row : rows) folders = folders && row.has_folder;
  if (folders && fs::exists(folder / "compare_trajectories.png"))
    for (const StudyRow& row : rows) {
      const StudyRun plan = study.run(row.index);
      runs.push_back(read_run_folder(folder / plan.folder));
      runs.back().folder = plan.folder;
      labels.push_back(plan.label);
    }
  std::map<std::string, std::string> svgs;
  draw_at_print_sizes(svgs, [&](int w, int h) {
    std::vector<Figure> figures = study_figures(study, stats, w, h);
    if (!runs.empty())
      for (Figure& f : compare_figures(runs, labels, w, h, study_compare_subtitle(study, runs.size())))
        figures.push_back(std::move(f));
    return figures;
  });
  return svgs;
}

}  // namespace

PrintSize print_size(const std::string& figure_file) {
  // small multiples and several panels take the page's width; one plot, a column
  static const std::set<std::string> wide{"lattice.png",           "metrics.png",          "sweep.png",
                                          "sweep_heatmap.png",     "compare_positions.png", "compare_velocities.png",
                                          "compare_metrics.png"};
  return wide.count(figure_file) ? PrintSize{kPage, kPageHeight, true} : PrintSize{kColumn, kColumnHeight, false};
}

PrintFigures::Folder& PrintFigures::drawn(const fs::path& folder) {
  const auto known = folders_.find(folder);
  if (known != folders_.end()) return known->second;
  Folder& f = folders_[folder];
  try {
    f.svgs = fs::exists(folder / "study.json") ? redraw_sweep(folder) : redraw_run(folder);
  } catch (const std::exception& e) {
    f.failed = e.what();
  }
  return f;
}

std::string PrintFigures::svg(const fs::path& png, std::string& why) {
  const Folder& f = drawn(png.parent_path());
  if (!f.failed.empty()) {
    why = f.failed;
    return "";
  }
  const auto at = f.svgs.find(png.filename().string());
  if (at == f.svgs.end()) {
    why = "swarmbox does not draw it again from the folder";
    return "";
  }
  return at->second;
}

}  // namespace swarmbox
