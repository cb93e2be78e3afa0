// swarmbox sweep WORLD: one run per value of a key. Every variant's outputs in DIR/<index>_<label>/,
// and beside them sweep.csv, sweep.png, the compare figures and summary.json — one transaction.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "commands.hpp"
#include "interrupts.hpp"
#include "swarmbox/io/atomic_file.hpp"
#include "swarmbox/io/output_folder.hpp"
#include "swarmbox/io/report_html.hpp"
#include "swarmbox/io/verdicts.hpp"
#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/render/pictures.hpp"
#include "swarmbox/study/compare.hpp"
#include "swarmbox/study/sweep.hpp"

namespace swarmbox::cli {
namespace fs = std::filesystem;
namespace {

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(5) << v;
  return s.str();
}

std::string number(const std::optional<double>& v, const char* missing) {
  return v ? number(*v) : missing;
}

// The table as text, the header first: what the terminal and report.html show.
std::vector<std::vector<std::string>> sweep_table(const Sweep& sweep) {
  std::vector<std::vector<std::string>> rows;
  const RunResult& first = sweep.rows[0].result;
  std::vector<std::string> header{sweep.spec.key, "robots"};
  if (first.flocking)
    header.insert(header.end(), {"min separation", "last quarter", "cohesion radius", "components", "v disagree"});
  else if (first.consensus)
    header.insert(header.end(), {"lambda2", "rate k*l2", "rate (dt)", "measured", "t consensus"});
  else
    header.insert(header.end(), {"final distance", "reached"});
  header.push_back("collisions");
  rows.push_back(header);
  for (const SweepRow& row : sweep.rows) {
    const RunResult& r = row.result;
    std::vector<std::string> cells{row.label, std::to_string(row.world.robots.size())};
    if (const auto& f = r.flocking) {
      cells.insert(cells.end(),
                   {number(f->min_separation), number(f->min_separation_last_quarter), number(f->cohesion_radius),
                    std::to_string(f->final_components), number(f->final_velocity_disagreement)});
    } else if (const auto& c = r.consensus) {
      const bool trivial = c->nothing_to_agree_on();
      cells.insert(cells.end(), {number(c->graph.algebraic_connectivity), number(c->predicted.rate_continuous),
                                 number(c->predicted.rate_discrete),
                                 trivial                 ? "n/a"
                                 : !c->rate_comparable() ? "blocked"
                                                         : number(c->measured_rate, "n/a"),
                                 trivial ? "n/a" : number(c->time_to_consensus, "never")});
    } else if (const auto& n = r.navigation) {
      cells.insert(cells.end(), {number(n->max_final_distance()), n->all_reached() ? "yes" : "no"});
    }
    cells.push_back(std::to_string(r.collisions.episodes));
    rows.push_back(cells);
  }
  return rows;
}

// The table, its columns as wide as their widest cell.
void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c == 0)
        std::cout << std::left << std::setw(static_cast<int>(width[c])) << row[c];
      else
        std::cout << "  " << std::right << std::setw(static_cast<int>(width[c])) << row[c];
    }
    std::cout << "\n";
  }
}

}  // namespace

int sweep_command(const SweepArgs& args) {
  const InterruptGuard interrupts;
  return with_exit_status([&] {
    const World base = load(args);
    require_controller(base, args);
    const std::vector<Override> sets = overrides(args);
    if (!args.vary.empty() && base.sweep) std::cerr << "note: --vary replaces the world's own sweep\n";
    SweepSpec spec = !args.vary.empty() ? parse_vary(args.vary, args.labels) : base.sweep ? *base.sweep : SweepSpec{};
    if (spec.values.empty())
      throw WorldError(args.world, "sweep", "nothing to sweep: the world has no sweep key and no --vary was given");
    if (args.vary.empty() && !args.labels.empty()) spec.labels = parse_labels(args.labels, spec.values.size());
    // every variant is validated before any is run, so a bad value costs nothing
    for (const std::string& v : spec.values) {
      std::vector<Override> variant = sets;
      variant.push_back({spec.key, v});
      load_world(args.world, variant);
    }
    const fs::path target = args.out.empty() ? fs::path("renders") / fs::path(args.world).stem() : fs::path(args.out);
    OutputTransaction out(target);
    SweepOptions options;
    std::tie(options.outputs.width, options.outputs.height) = parse_size(args.size);
    options.outputs.svg = args.svg;
    options.cancel = InterruptGuard::flag();
    options.on_variant = [&](std::size_t i) {
      if (!args.quiet) std::cerr << "\rvariant " << i + 1 << "/" << spec.values.size() << std::flush;
    };
    const Sweep sweep = run_sweep(args.world, sets, spec, out.folder(), options);
    if (!args.quiet) std::cerr << "\r\033[K";
    const auto table = sweep_table(sweep);
    print_table(table);

    const CancelFlag cancel(InterruptGuard::flag());
    write_file_atomically(out.folder() / "sweep.csv", sweep_csv(sweep));
    auto canvas = make_canvas(options.outputs.width, options.outputs.height);
    write_figures({sweep_figure(sweep, options.outputs.width, options.outputs.height)}, out.folder(), *canvas, cancel,
                  args.svg);
    std::vector<RunOnDisk> runs;
    std::vector<std::string> labels;
    for (const SweepRow& row : sweep.rows) {
      runs.push_back(read_run_folder(out.folder() / row.folder));
      runs.back().folder = row.folder;  // as the sweep's own files name it
      labels.push_back(row.label);
    }
    CompareOptions compare;
    compare.width = options.outputs.width;
    compare.height = options.outputs.height;
    compare.svg = args.svg;
    compare.subtitle = std::to_string(runs.size()) + " runs of " + base.name + ", " + spec.key + " varied";
    const auto compared = write_comparison(runs, labels, out.folder(), compare, cancel);
    if (!base.yaml.empty()) write_file_atomically(out.folder() / "world.yaml", base.yaml);
    SweepReport report;
    report.title = base.name;
    report.subtitle = "sweep of " + spec.key + " over " + std::to_string(spec.values.size()) + " values";
    report.world_yaml = base.yaml;
    report.header = table.front();
    report.rows.assign(table.begin() + 1, table.end());
    report.figures.push_back("sweep.png");
    for (const fs::path& f : compared) report.figures.push_back(f.filename().string());
    for (const SweepRow& row : sweep.rows) {
      const auto verdicts = run_verdicts(row.world, row.result);
      // the controller's own line says most; the collision line comes first
      report.runs.push_back({row.label, row.folder, verdicts.empty() ? std::string() : verdicts.back()});
    }
    write_file_atomically(out.folder() / "report.html", sweep_report_html(report));
    write_file_atomically(out.folder() / "summary.json", sweep_json(sweep).dump(2) + "\n");
    out.commit();

    for (const SweepRow& row : sweep.rows) std::cout << "wrote " << (out.target() / row.folder).string() << "/\n";
    for (const char* file : {"sweep.csv", "sweep.png"}) std::cout << "wrote " << (out.target() / file).string() << "\n";
    for (const fs::path& f : compared) std::cout << "wrote " << (out.target() / f.filename()).string() << "\n";
    for (const char* file : {"summary.json", "report.html"})
      std::cout << "wrote " << (out.target() / file).string() << "\n";
    return static_cast<int>(kOk);
  });
}

}  // namespace swarmbox::cli
