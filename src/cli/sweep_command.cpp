// swarmbox sweep WORLD: one run per value of a key, a table, sweep.csv and sweep.png.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "cli.hpp"
#include "commands.hpp"
#include "swarmbox/io/atomic_file.hpp"
#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/study/sweep.hpp"

namespace swarmbox::cli {
namespace fs = std::filesystem;
namespace {

// --vary KEY=V1,V2,...
SweepSpec parse_vary(const std::string& text) {
  const Override o = parse_override(text);
  SweepSpec spec{o.key, {}};
  std::size_t start = 0;
  while (start <= o.value.size()) {
    const std::size_t comma = o.value.find(',', start);
    const std::string v = o.value.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (v.empty()) throw WorldError("--vary " + text, o.key, "empty value in the list");
    spec.values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return spec;
}

void print_table(const Sweep& sweep) {
  const bool consensus = sweep.rows[0].result.consensus.has_value();
  std::cout << std::left << std::setw(12) << sweep.spec.key.substr(0, 11) << std::right << std::setw(8) << "robots";
  const bool flocking = sweep.rows[0].result.flocking.has_value();
  if (flocking)
    std::cout << std::setw(16) << "min separation" << std::setw(16) << "cohesion radius" << std::setw(12)
              << "components" << std::setw(14) << "v disagree";
  else if (consensus)
    std::cout << std::setw(12) << "lambda2" << std::setw(14) << "rate k*l2" << std::setw(14) << "rate (dt)"
              << std::setw(14) << "measured" << std::setw(14) << "t consensus";
  else
    std::cout << std::setw(16) << "final distance" << std::setw(10) << "reached";
  std::cout << std::setw(12) << "collisions"
            << "\n";
  for (const SweepRow& row : sweep.rows) {
    const RunResult& r = row.result;
    std::cout << std::left << std::setw(12) << row.value << std::right << std::setw(8) << row.world.robots.size()
              << std::setprecision(5);
    if (const auto& f = r.flocking) {
      std::cout << std::setw(16) << f->min_separation << std::setw(16) << f->cohesion_radius << std::setw(12)
                << f->final_components << std::setw(14) << f->final_velocity_disagreement;
    } else if (const auto& c = r.consensus) {
      std::cout << std::setw(12) << c->graph.algebraic_connectivity << std::setw(14) << c->predicted.rate_continuous
                << std::setw(14) << c->predicted.rate_discrete << std::setw(14)
                << (c->measured_rate ? std::to_string(*c->measured_rate) : "n/a") << std::setw(14)
                << (c->time_to_consensus ? std::to_string(*c->time_to_consensus) : "never");
    } else if (const auto& n = r.navigation) {
      std::cout << std::setw(16) << n->max_final_distance() << std::setw(10) << (n->all_reached() ? "yes" : "no");
    }
    std::cout << std::setw(12) << r.collisions.episodes << "\n";
  }
}

}  // namespace

int sweep_command(const SweepArgs& args) {
  return with_exit_status([&] {
    const World base = load(args);
    require_controller(base, args);
    const std::vector<Override> sets = overrides(args);
    if (!args.vary.empty() && base.sweep) std::cerr << "note: --vary replaces the world's own sweep\n";
    const SweepSpec spec = !args.vary.empty() ? parse_vary(args.vary) : base.sweep ? *base.sweep : SweepSpec{};
    if (spec.values.empty())
      throw WorldError(args.world, "sweep", "nothing to sweep: the world has no sweep key and no --vary was given");
    // every variant is validated before any is run, so a bad value costs nothing
    for (const std::string& v : spec.values) {
      std::vector<Override> variant = sets;
      variant.push_back({spec.key, v});
      load_world(args.world, variant);
    }
    const Sweep sweep = run_sweep(args.world, sets, spec, [&](std::size_t i) {
      if (!args.quiet) std::cerr << "\rvariant " << i + 1 << "/" << spec.values.size() << std::flush;
    });
    if (!args.quiet) std::cerr << "\r\033[K";
    print_table(sweep);

    const fs::path folder = args.out.empty() ? fs::path("renders") / fs::path(args.world).stem() : fs::path(args.out);
    fs::create_directories(folder);
    write_file_atomically(folder / "sweep.csv", sweep_csv(sweep));
    auto canvas = make_canvas(1280, 720);
    write_figures({sweep_figure(sweep, 1280, 720)}, folder, *canvas);
    std::cout << "wrote " << (folder / "sweep.csv").string() << "\nwrote " << (folder / "sweep.png").string() << "\n";
    return static_cast<int>(kOk);
  });
}

}  // namespace swarmbox::cli
