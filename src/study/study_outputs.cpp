#include "swarmbox/study/study_outputs.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "swarmbox/outputs/atomic_file.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/outputs/report_html.hpp"
#include "swarmbox/outputs/trajectory_csv.hpp"
#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/study/compare.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

std::optional<double> cell_value(const std::string& cell) {
  if (cell == "true") return 1.0;
  if (cell == "false") return 0.0;
  if (cell.empty()) return std::nullopt;
  double v = 0.0;
  const auto parsed = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (parsed.ec != std::errc() || parsed.ptr != cell.data() + cell.size()) return std::nullopt;
  return v;
}

void number(std::string& out, double v) {
  out += ',';
  if (std::isfinite(v)) append_number(out, v);
}

std::string short_number(double v) {
  std::ostringstream s;
  s << std::setprecision(4) << v;
  return s.str();
}

std::string point_label(const Study& study, const std::vector<std::size_t>& values) {
  std::string label;
  for (std::size_t a = 0; a < values.size(); ++a) {
    if (!label.empty()) label += " · ";
    label += study.value_label(a, values[a]);
  }
  return label;
}

}  // namespace

const Spread* GridPointStats::find(const Study& study, const std::string& metric) const {
  for (std::size_t m = 0; m < study.metrics().size(); ++m)
    if (study.metrics()[m].name == metric) return &metrics[m];
  return nullptr;
}

std::vector<GridPointStats> grid_statistics(const Study& study, const std::vector<StudyRow>& rows) {
  const std::size_t columns = study.metrics().size();
  std::vector<GridPointStats> stats(study.grid_points());
  std::vector<std::vector<std::vector<double>>> samples(study.grid_points(), std::vector<std::vector<double>>(columns));
  for (std::size_t g = 0; g < stats.size(); ++g) {
    stats[g].grid_point = g;
    stats[g].values = study.run(g * study.seeds_per_point()).values;
    stats[g].label = point_label(study, stats[g].values);
  }
  for (const StudyRow& row : rows) {
    GridPointStats& point = stats[row.index / study.seeds_per_point()];
    ++point.runs;
    if (!row.error.empty()) {
      ++point.failed;
      continue;
    }
    for (std::size_t m = 0; m < columns && m < row.metrics.size(); ++m)
      if (const auto v = cell_value(row.metrics[m])) samples[row.index / study.seeds_per_point()][m].push_back(*v);
  }
  for (std::size_t g = 0; g < stats.size(); ++g)
    for (std::size_t m = 0; m < columns; ++m) {
      Spread s = study.metrics()[m].flag ? proportion_spread(samples[g][m]) : spread_of(samples[g][m]);
      // the mean of what cannot be negative cannot be: neither can its interval
      if (study.metrics()[m].nonnegative && s.low < 0.0) s.low = 0.0;
      stats[g].metrics.push_back(s);
    }
  return stats;
}

std::string missing_reason(const Study& study, const GridPointStats& point, const std::string& metric) {
  if (point.runs > 0 && point.failed == point.runs) return "failed";
  const auto fraction = [&](const char* name) {
    const Spread* s = point.find(study, name);
    return s && s->n > 0 ? s->mean : 0.0;
  };
  if (fraction("nothing_to_agree_on") == 1.0) return "n/a";
  if (metric == "measured_rate" && fraction("rate_comparable") == 0.0) {
    // what kept every run's rate from measuring the graph, as the runs say it
    const Spread* blocked = point.find(study, "blocked_at");
    if (fraction("split") == 1.0) return "network split";
    if (blocked && blocked->n > 0 && static_cast<std::size_t>(blocked->n) == point.runs - point.failed)
      return "blocked by contact";
    if (fraction("split") > 0.0 || (blocked && blocked->n > 0)) return "split or blocked";
    return "no comparable rate";  // not fitted, or the network changed under it
  }
  if (metric == "time_to_consensus" || metric == "time_reached") return "never";
  return "n/a";
}

std::string study_csv(const Study& study, const std::vector<StudyRow>& rows) {
  std::string out = study.csv_header() + '\n';
  for (const StudyRow& row : rows) out += study.csv_line(row) + '\n';
  return out;
}

std::string study_stats_csv(const Study& study, const std::vector<GridPointStats>& stats) {
  std::string out;
  for (const SweepSpec& a : study.spec().axes) out += csv_field(a.key) + ',';
  out += "label,runs,failed";
  for (const Metric& m : study.metrics())
    for (const char* s : {"_n", "_mean", "_std", "_min", "_max", "_ci95_low", "_ci95_high"}) out += ',' + m.name + s;
  out += '\n';
  for (const GridPointStats& p : stats) {
    for (std::size_t a = 0; a < p.values.size(); ++a) out += csv_field(study.spec().axes[a].values[p.values[a]]) + ',';
    out += csv_field(p.label) + ',' + std::to_string(p.runs) + ',' + std::to_string(p.failed);
    for (const Spread& s : p.metrics) {
      out += ',' + std::to_string(s.n);
      for (double v : {s.mean, s.std, s.min, s.max, s.low, s.high}) number(out, v);
    }
    out += '\n';
  }
  return out;
}

std::string study_timing_csv(const std::vector<StudyRow>& rows) {
  std::string out = "run,rank,wall_s\n";
  for (const StudyRow& row : rows) {
    out += std::to_string(row.index) + ',' + std::to_string(row.rank);
    number(out, row.wall_seconds);
    out += '\n';
  }
  return out;
}

Json study_summary_json(const Study& study, const std::vector<StudyRow>& rows,
                        const std::vector<GridPointStats>& stats) {
  Json description = study.description();
  description.erase("world_yaml");  // world.yaml holds it
  Json axes = Json::array();
  for (std::size_t a = 0; a < study.spec().axes.size(); ++a)
    axes.push_back({{"key", study.spec().axes[a].key}, {"axis", study.numeric(a) ? "numeric" : "categorical"}});
  description["axes_drawn"] = axes;
  Json failures = Json::array();
  std::size_t failed = 0;
  for (const StudyRow& row : rows)
    if (!row.error.empty() && failed++ < 100) failures.push_back({{"run", row.index}, {"error", row.error}});
  Json points = Json::array();
  for (const GridPointStats& p : stats) {
    Json values = Json::object();
    for (std::size_t a = 0; a < p.values.size(); ++a)
      values[study.spec().axes[a].key] = study.spec().axes[a].values[p.values[a]];
    Json metrics = Json::object();
    for (std::size_t m = 0; m < p.metrics.size(); ++m) {
      const Spread& s = p.metrics[m];
      const auto finite = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
      metrics[study.metrics()[m].name] = {{"n", s.n},
                                          {"mean", finite(s.mean)},
                                          {"std", finite(s.std)},
                                          {"min", finite(s.min)},
                                          {"max", finite(s.max)},
                                          {"ci95", {finite(s.low), finite(s.high)}}};
    }
    points.push_back(
        {{"values", values}, {"label", p.label}, {"runs", p.runs}, {"failed", p.failed}, {"metrics", metrics}});
  }
  return Json{{"sweep",
               {{"world", study.base().name},
                {"study", description},
                {"runs", rows.size()},
                {"failed", failed},
                {"failures", failures},
                {"grid_points", points}}}};
}

namespace {

std::vector<std::string> analysis_headlines(const Study& study) {
  switch (study.kind()) {
    case StudyKind::consensus:
      return {"lambda2", "rate_discrete", "measured_rate", "time_to_consensus", "collisions"};
    case StudyKind::flocking:
      return {"min_separation",   "min_separation_last_quarter", "cohesion_radius",
              "final_components", "final_velocity_disagreement", "collisions"};
    case StudyKind::navigation:
      return {"final_distance", "reached", "time_reached", "collisions"};
    case StudyKind::other:
      break;
  }
  return {"min_clearance", "collisions"};
}

}  // namespace

std::vector<std::string> headline_metrics(const Study& study) {
  std::vector<std::string> names = analysis_headlines(study);
  for (const std::string& m : study.user_metrics()) names.insert(names.end(), {m + "_final", m + "_mean"});
  return names;
}

std::vector<std::vector<std::string>> study_table(const Study& study, const std::vector<GridPointStats>& stats) {
  const bool seeds = study.seeds_per_point() > 1;
  std::vector<std::string> header;
  for (const SweepSpec& a : study.spec().axes) header.push_back(a.key);
  if (seeds) header.insert(header.end(), {"runs", "failed"});
  const std::vector<std::string> shown = headline_metrics(study);
  for (const std::string& m : shown) header.push_back(m);
  std::vector<std::vector<std::string>> table{header};
  for (const GridPointStats& p : stats) {
    std::vector<std::string> line;
    for (std::size_t a = 0; a < p.values.size(); ++a) line.push_back(study.value_label(a, p.values[a]));
    if (seeds) line.insert(line.end(), {std::to_string(p.runs), std::to_string(p.failed)});
    for (const std::string& m : shown) {
      const Spread* s = p.find(study, m);
      if (!s || s->n == 0) {
        line.push_back(p.runs == 0 ? "" : missing_reason(study, p, m));
      } else {
        std::string text = short_number(s->mean);
        // a half width at rounding's level (λ₂ = N whatever the seed) is no spread worth printing
        const double half = 0.5 * (s->high - s->low);
        if (seeds && std::isfinite(half) && half > 1e-9 * std::fabs(s->mean)) text += " ± " + short_number(half);
        if (seeds && s->n < p.runs - p.failed) text += " (" + std::to_string(s->n) + ")";
        line.push_back(text);
      }
    }
    table.push_back(line);
  }
  return table;
}

std::string study_compare_subtitle(const Study& study, std::size_t runs) {
  std::string keys;
  for (const SweepSpec& a : study.spec().axes) keys += (keys.empty() ? "" : ", ") + a.key;
  return std::to_string(runs) + " runs of " + study.base().name + ", " + keys + " varied";
}

std::string study_table_note(const Study& study) {
  if (study.seeds_per_point() <= 1) return "";
  return "Each cell: the mean over the grid point's " + std::to_string(study.seeds_per_point()) +
         " seeds ± the half-width of its 95% interval; (n) where only n of its runs reached the quantity.";
}

std::vector<fs::path> write_study_outputs(const Study& study, const std::vector<StudyRow>& rows, const fs::path& folder,
                                          const StudyOutputOptions& options, CancelFlag cancel) {
  std::vector<fs::path> written;
  const auto write = [&](const char* name, const std::string& text) {
    write_file_atomically(folder / name, text);
    written.push_back(folder / name);
  };
  const std::vector<GridPointStats> stats = grid_statistics(study, rows);
  write("sweep.csv", study_csv(study, rows));
  write("sweep_stats.csv", study_stats_csv(study, stats));
  write("sweep_timing.csv", study_timing_csv(rows));
  write("study.json", study.description().dump(2) + "\n");
  if (!study.base().yaml.empty()) write("world.yaml", study.base().yaml);

  auto canvas = make_canvas(options.width, options.height);
  std::vector<fs::path> drawn;
  {
    const double scale = figure_scale(options.width, options.height, options.dpi, options.font_scale);
    const FigureScale drawn_finer(scale);  // laid out for the inches, drawn at the pixels
    const auto [width, height] = layout_size(options.width, options.height, scale);
    std::vector<Figure> figures = study_figures(study, stats, width, height);
    drawn = write_figures(figures, folder, *canvas, cancel, options.svg, options.dpi, options.pdf);
  }

  // the runs drawn together, while that stays readable and their folders are there
  bool folders = rows.size() <= options.compare_up_to;
  for (const StudyRow& row : rows) folders = folders && row.has_folder;
  if (folders) {
    std::vector<RunOnDisk> runs;
    std::vector<std::string> labels;
    for (const StudyRow& row : rows) {
      const StudyRun plan = study.run(row.index);
      runs.push_back(read_run_folder(folder / plan.folder));
      runs.back().folder = plan.folder;  // as the study's own files name it
      labels.push_back(plan.label);
    }
    CompareOptions compare;
    compare.width = options.width;
    compare.height = options.height;
    compare.dpi = options.dpi;
    compare.font_scale = options.font_scale;
    compare.svg = options.svg;
    compare.pdf = options.pdf;
    compare.subtitle = study_compare_subtitle(study, runs.size());
    for (const fs::path& f : write_comparison(runs, labels, folder, compare, cancel)) drawn.push_back(f);
  }
  written.insert(written.end(), drawn.begin(), drawn.end());

  SweepReport report;
  report.title = study.base().name;
  std::string keys;
  for (const SweepSpec& a : study.spec().axes)
    keys += (keys.empty() ? "" : " × ") + a.key + " (" + std::to_string(a.values.size()) + ")";
  report.subtitle = "sweep of " + keys +
                    (study.seeds_per_point() > 1 ? " × " + std::to_string(study.seeds_per_point()) + " seeds" : "") +
                    ": " + std::to_string(rows.size()) + " runs";
  report.world_yaml = study.base().yaml;
  const auto table = study_table(study, stats);
  report.header = table.front();
  report.rows.assign(table.begin() + 1, table.end());
  report.table_note = study_table_note(study);
  for (const fs::path& f : drawn)
    if (f.extension() == ".png") report.figures.push_back(f.filename().string());
  constexpr std::size_t kLinked = 500;  // a page, not a database: sweep.csv lists them all
  for (const StudyRow& row : rows) {
    if (report.runs.size() == kLinked) break;
    const StudyRun plan = study.run(row.index);
    report.runs.push_back({plan.label, row.has_folder ? plan.folder : "", row.error.empty() ? row.verdict : row.error});
  }
  write("report.html", sweep_report_html(report));
  write("summary.json", study_summary_json(study, rows, stats).dump(2) + "\n");
  return written;
}

}  // namespace swarmbox
