#include "commands.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <tuple>

#include "cli.hpp"
#include "interrupts.hpp"
#include "plugins.hpp"
#include "progress.hpp"
#include "swarmbox/analysis/spectral.hpp"
#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/sim/resources.hpp"
#include "swarmbox/analysis/start_warnings.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/outputs/verdicts.hpp"
#include "swarmbox/world_files/world_loader.hpp"
#include "swarmbox/render/pictures.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/study/study.hpp"

namespace swarmbox::cli {
namespace fs = std::filesystem;
namespace {

fs::path default_output_folder(const std::string& world_file) {
  return fs::path("renders") / fs::path(world_file).stem();
}

OutputOptions output_options(const RunArgs& args) {
  OutputOptions o;
  o.every = args.every;
  set_trajectory_formats(o, args.format);
  o.plots = args.plots;
  o.svg = args.svg;
  o.pdf = args.pdf;
  o.unwrap_angles = args.unwrap_angles;
  o.frames = args.frames;
  o.video = args.video;
  o.fps = args.fps;
  o.speed = args.speed;
  std::tie(o.width, o.height) = parse_size(args.size, args.dpi);
  o.dpi = args.dpi;
  o.font_scale = args.font_scale;
  if (o.plots) figure_scale(o);  // a size too small for its text at that dpi: refused before the run
  return o;
}

int simulate_and_write(const World& world, const RunArgs& args) {
  require_controller(world, args);
  const OutputOptions outputs = output_options(args);
  Progress progress(args.quiet);
  // --quiet: errors only (they reach stderr from the command's caller)
  std::ostream nowhere(nullptr);
  std::ostream& say = args.quiet ? nowhere : std::cout;
  std::ostream& note = args.quiet ? nowhere : std::cerr;
  const CancelFlag cancel(InterruptGuard::flag(), &progress);
  check_resources(world, &outputs);  // before anything is allocated
  // lock the output folder before the run, so a second run into it stops at once
  OutputTransaction folder(args.out.empty() ? default_output_folder(args.world) : fs::path(args.out),
                           {OutputKind::run, inputs_of(args)});
  for (const fs::path& stale : folder.stale_removed())
    note << "note: removed " << stale.string() << ", left by an interrupted run\n";
  const std::vector<std::string> up_front = start_warnings(world);
  for (const std::string& w : up_front) note << "warning: " << w << "\n";
  Simulation sim(world, outputs);
  if (const std::string thinned = csv_stride_note(world, outputs.every); !thinned.empty())
    note << "note: " << thinned << "\n";
  {
    RunOptions options;
    options.on_step = [&](std::int64_t k) { progress.update(k, world.time.steps); };
    options.cancel = InterruptGuard::flag();
    sim.run(options);
  }
  const RunResult result = sim.result();
  const OutputsWritten written = sim.write_outputs(folder, outputs, cancel);
  progress.clear();

  const PicturesWritten& drawn = written.pictures;
  say << "wrote " << written.trajectory.string() << "\n";
  if (!written.trajectory_h5.empty() && written.trajectory_h5 != written.trajectory)
    say << "wrote " << written.trajectory_h5.string() << "\n";
  say << "wrote " << written.summary.string() << "\n";
  if (!written.world.empty()) say << "wrote " << written.world.string() << "\n";
  for (const fs::path& f : written.details) say << "wrote " << f.string() << "\n";
  for (const fs::path& f : drawn.figures) say << "wrote " << f.string() << "\n";
  if (drawn.frames)
    say << "wrote " << drawn.frames << " frames in " << (folder.target() / "frames").string() << "\n";
  if (!drawn.video.empty()) say << "wrote " << drawn.video.string() << " (" << drawn.encoder << ")\n";
  if (!written.report.empty()) say << "wrote " << written.report.string() << "\n";
  for (const std::string& line : run_verdicts(world, result)) say << line << "\n";
  for (const std::string& w : run_warnings(world, result))
    if (std::find(up_front.begin(), up_front.end(), w) == up_front.end()) note << "warning: " << w << "\n";

  if (args.fail_on_collision && result.collisions.episodes > 0) {
    std::cerr << "error: --fail-on-collision: " << collision_verdict(world, result) << "\n";
    return kCollided;
  }
  return kOk;
}

}  // namespace

std::vector<fs::path> inputs_of(const WorldArgs& args) {
  std::vector<fs::path> inputs{args.world};
  inputs.insert(inputs.end(), args.plugins.begin(), args.plugins.end());
  return inputs;
}

std::vector<Override> overrides(const WorldArgs& args) {
  std::vector<Override> result;
  for (const std::string& s : args.sets) result.push_back(parse_override(s));
  return result;
}

World load(const WorldArgs& args) {
  set_memory_limit(args.max_memory.empty() ? 0.0 : parse_bytes(args.max_memory));
  load_plugins(args.plugins);
  return load_world(args.world, overrides(args));
}

void require_controller(const World& world, const WorldArgs& args) {
  if (std::holds_alternative<NoController>(world.controller) && world.group_controllers.empty())
    throw WorldError(args.world, "controller",
                     "the world names no controller: this command needs one (a built-in type, or one a --plugin "
                     "registers)");
}

int with_exit_status(const std::function<int()>& body) {
  try {
    return body();
  } catch (const WorldError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const NumericalBlowUp& e) {
    std::cerr << "error: " << e.what() << "; nothing written\n";
    return kBlowUp;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const RunCancelled&) {
    std::cerr << "interrupted; nothing written, the output folder is as it was\n";
    return interrupted_status();
  } catch (const OutputFolderBusy& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kFailure;
  }
}

int run_command(const RunArgs& args) {
  const InterruptGuard interrupts;  // the whole command: loading, stepping, writing
  return with_exit_status([&] { return simulate_and_write(load(args), args); });
}

namespace {

void print_matrix(std::ostream& out, const char* name, const Eigen::MatrixXd& m) {
  out << name << " =\n";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out << "  ";
    for (Eigen::Index j = 0; j < m.cols(); ++j) out << std::setw(7) << m(i, j);
    out << "\n";
  }
}

template <class T>
std::string list(const std::vector<T>& items) {
  std::ostringstream s;
  s << "[";
  for (std::size_t i = 0; i < items.size(); ++i) s << (i ? ", " : "") << items[i];
  s << "]";
  return s.str();
}

}  // namespace

int graph_command(const GraphArgs& args) {
  return with_exit_status([&] {
    const World world = load(args);
    if (!world.network) throw WorldError(args.world, "network", "the world has no network to analyze");
    const State s0 = initial_state(world);
    const GraphAnalysis g = analyze_network(*world.network, s0);
    std::vector<Vec2> p(s0.size());
    for (std::size_t i = 0; i < s0.size(); ++i) p[i] = s0.position(i);
    const auto* spec = std::get_if<ConsensusSpec>(&world.controller);
    const ConsensusPrediction c = predict_consensus(g, p, spec ? spec->gain : 1.0, world.time.dt);
    if (args.json) {
      ConsensusOutcome o;
      o.graph = g;
      o.predicted = c;
      std::cout << Json{{"graph", graph_json(g)}, {"consensus", {{"predicted", consensus_json(o)["predicted"]}}}}.dump(
                       2)
                << "\n";
      return static_cast<int>(kOk);
    }
    std::cout << world.name << ": " << g.n << " robots, " << (g.directed ? "directed" : "undirected")
              << (world.network->type == NetworkSpec::Type::radius ? " (radius network, at t = 0)" : "") << "\n"
              << "convention: a_ij > 0 means robot i hears robot j; D_ii = sum_j a_ij; L = D - A\n";
    if (g.n <= 12) {
      print_matrix(std::cout, "A", g.adjacency);
      print_matrix(std::cout, "D", g.degree);
      print_matrix(std::cout, "L", g.laplacian);
    }
    std::cout << "eigenvalues of L:";
    for (std::size_t k = 0; k < std::min<std::size_t>(g.eigenvalues.size(), 12); ++k) {
      const auto l = g.eigenvalues[k];
      std::cout << " " << l.real();
      if (l.imag() != 0.0) std::cout << (l.imag() > 0 ? "+" : "") << l.imag() << "i";
    }
    if (!g.spectrum_complete)
      std::cout << " ... the largest " << g.largest_eigenvalue << " (of " << g.n << "; above " << kDenseSpectrumLimit
                << " robots the sparse solver finds the smallest " << kSparseSmallest << " and the largest of each component)";
    else if (g.eigenvalues.size() > 12)
      std::cout << " ... (" << g.eigenvalues.size() << " in all, the largest " << g.largest_eigenvalue << ")";
    std::cout << "\nalgebraic connectivity (lambda2): " << g.algebraic_connectivity << "\n"
              << (g.directed ? "strongly connected components: " : "components: ") << g.components.size();
    if (g.components.size() <= 12 && g.n <= 100) {
      for (const auto& comp : g.components) std::cout << " " << list(comp);
    } else {
      std::cout << " of sizes";
      for (std::size_t k = 0; k < std::min<std::size_t>(g.components.size(), 12); ++k)
        std::cout << " " << g.components[k].size();
      if (g.components.size() > 12) std::cout << " ...";
    }
    std::cout << "\n";
    if (g.directed)
      std::cout << "rooted spanning tree: " << (!g.spanning_tree           ? std::string("no")
                                                  : g.roots.size() <= 12 ? "yes, roots " + list(g.roots)
                                                                         : "yes, " + std::to_string(g.roots.size()) + " roots") << "\n";
    std::cout << "prediction: " << c.explanation << "\n";
    for (std::size_t k = 0; k < c.points.size(); ++k)
      std::cout << "  meets at (" << c.points[k].x << ", " << c.points[k].y << ")"
                << (c.points.size() > 1 ? " for robots " + list(c.groups[k]) : "") << "\n";
    std::cout << "rate: continuous k*lambda = " << c.rate_continuous << " /s; discrete (dt = " << world.time.dt
              << " s): factor " << c.step_factor << " per step = " << c.rate_discrete << " /s; "
              << (c.stable ? "stable" : "UNSTABLE");
    if (c.dt_bound > 0.0)
      std::cout << " (dt < " << c.dt_bound << " s)\n";
    else
      std::cout << " for any dt (no robot hears another: nothing moves)\n";
    return static_cast<int>(kOk);
  });
}

int check_command(const CheckArgs& args) {
  return with_exit_status([&] {
    const World world = load(args);
    const ResourceEstimate e = estimate_run(world, nullptr);
    std::cout << args.world << ": ok: '" << world.name << "', " << world.robots.size() << " robot"
              << (world.robots.size() == 1 ? "" : "s") << ", " << world.obstacles.size() << " obstacle"
              << (world.obstacles.size() == 1 ? "" : "s") << ", " << world.time.steps << " steps of " << world.time.dt
              << " s, physics " << to_string(world.physics) << "; a run needs about " << human_bytes(e.memory)
              << " of memory\n";
    // every warning a run of it would give before or because of its set-up
    for (const std::string& w : setup_warnings(world)) std::cerr << "warning: " << w << "\n";
    if (const std::string note = csv_stride_note(world, 0); !note.empty()) std::cerr << "note: " << note << "\n";
    if (world.sweep) {
      // the study `swarmbox sweep` would run, every grid point loaded as it would be
      const Study study(args.world, overrides(args), *world.sweep);
      study.validate();
      std::cout << "sweep: " << study.grid_points() << " grid point" << (study.grid_points() == 1 ? "" : "s");
      for (const SweepSpec& a : world.sweep->axes) std::cout << (&a == &world.sweep->axes[0] ? " (" : " × ") << a.key;
      std::cout << ") × " << study.seeds_per_point() << " seed" << (study.seeds_per_point() == 1 ? "" : "s") << " = "
                << study.size() << " runs\n";
    }
    return static_cast<int>(kOk);
  });
}

}  // namespace swarmbox::cli
