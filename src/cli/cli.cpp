#include "cli.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "completion.hpp"
#include "python_plugins.hpp"
#include "../world_files/suggest.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/version.hpp"
#include "swarmbox/world_files/text_file.hpp"

namespace swarmbox::cli {

namespace {

// --size, --dpi, --font-scale and --context, as every command that draws figures takes them
// (output_options.hpp); the context's type sizes fold into the font scale once the line is parsed
void add_figure_options(CLI::App* app, std::string& size, double& dpi, double& font_scale) {
  app->add_option("--size", size, "figure size WxH in pixels (default 1280x720), or in inches at the dpi: 3.35x2.2in");
  app->add_option("--dpi", dpi, "the figures' pixels per inch: text and lines keep their size in points (matplotlib's 100)")
      ->capture_default_str()
      ->check(CLI::Range(10.0, 2400.0));
  app->add_option("--font-scale", font_scale, "text, lines and markers of the figures this much larger")
      ->capture_default_str()
      ->check(CLI::Range(0.25, 8.0));
  auto context = std::make_shared<std::string>("notebook");
  app->add_option("--context", *context,
                  "the figures' type sizes, as seaborn's contexts: paper (tick labels 7 pt), notebook, talk")
      ->capture_default_str()
      ->check(CLI::IsMember({"paper", "notebook", "talk"}));
  app->parse_complete_callback([context, &font_scale] { font_scale *= context_scale(*context); });
}

// range checks that say what is wanted (CLI11's own print the limits of a double)
const CLI::Validator kAtLeastOne(
    [](std::string& text) {
      try {
        std::size_t used = 0;
        const long long v = std::stoll(text, &used);
        if (used == text.size() && v >= 1) return std::string();
      } catch (const std::exception&) {
      }
      return "must be a whole number ≥ 1, got " + text;
    },
    "K ≥ 1");

CLI::Validator positive_number(double at_most) {
  return CLI::Validator(
      [at_most](std::string& text) {
        try {
          std::size_t used = 0;
          const double v = std::stod(text, &used);
          if (used == text.size() && v > 0.0 && v <= at_most) return std::string();
        } catch (const std::exception&) {
        }
        std::ostringstream msg;
        msg << "must be a number > 0" << (at_most < 1e300 ? " and ≤ " + std::to_string(static_cast<int>(at_most)) : "")
            << ", got " << text;
        return msg.str();
      },
      "> 0");
}

void add_world_options(CLI::App* app, WorldArgs& args, const char* set_help) {
  app->add_option("world", args.world, "world file (YAML)")->required();
  app->add_option("--set", args.sets, set_help)->take_all();
  app->add_option("--plugin", args.plugins,
                  "a shared library that registers controllers of its own, which the world may name (repeatable)");
  app->add_option("--max-memory", args.max_memory,
                  "memory a run may use, e.g. 8G (default: what the system has available); bigger runs are refused "
                  "up front");
}

std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  const std::function<bool(const CLI::App*)> every = [](const CLI::App*) { return true; };
  for (const CLI::App* sub : app.get_subcommands(every)) names.push_back(sub->get_name());
  return names;
}

// "swarmbox rn": the nearest command, as git and cargo say it
int unknown_command(const std::vector<std::string>& names, const std::string& word) {
  const std::string guess = nearest_word(word, names);
  std::cerr << "error: '" << word << "' is not a swarmbox command" << (guess.empty() ? "" : " (did you mean '" + guess + "'?)")
            << "; the commands: " << join(names, ", ") << " (swarmbox --help)\n";
  return kBadInput;
}

// "swarmbox run w.yaml --evry 2": the option meant, as git and cargo say it; empty when every
// option is known (the error is then CLI11's own)
std::string unknown_option(const CLI::App& app, int argc, const char* const* argv) {
  const CLI::App* command = &app;
  if (argc > 1) {
    try {
      command = app.get_subcommand(argv[1]);
    } catch (const CLI::OptionNotFound&) {
    }
  }
  std::vector<std::string> names;
  for (const CLI::Option* o : command->get_options()) {
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : o->get_snames()) names.push_back("-" + n);
  }
  for (int k = command == &app ? 1 : 2; k < argc; ++k) {
    const std::string word = std::string(argv[k]).substr(0, std::string(argv[k]).find('='));
    if (word.size() < 2 || word[0] != '-' || std::find(names.begin(), names.end(), word) != names.end()) continue;
    if (word.find_first_not_of("-0123456789.e") == std::string::npos) continue;  // a negative number
    const std::string guess = nearest_word(word, names);
    const std::string where = command == &app ? "swarmbox" : "swarmbox " + command->get_name();
    return "unknown option '" + word + "' for " + where + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
           "; " + where + " --help lists them";
  }
  return "";
}

}  // namespace

int run_cli(int argc, const char* const* argv) {
  CLI::App app{"swarmbox: a 2-D multi-robot simulator (potential fields, consensus, flocking) on Box2D", "swarmbox"};
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // --help shows each option's default
  app.set_version_flag("--version", "swarmbox " SWARMBOX_VERSION_STRING);
  app.footer("exit status: 0 done; 1 an I/O or internal error, or a failed check (test); 2 bad input; 3 a collision "
             "with --fail-on-collision; 4 a numerical blow-up; 5 no world to test (test); 130 interrupted\n");

  RunArgs run;
  CLI::App* run_app = app.add_subcommand("run", "simulate a world and write trajectory.csv and summary.json");
  add_world_options(run_app, run, "override a world key, e.g. --set controller.beta=20 (repeatable)");
  run_app->add_option("--out", run.out, "output folder (default: renders/<world file stem>/)");
  run_app
      ->add_option("--every", run.every,
                   "record every K-th step in trajectory.csv (the last is always recorded); default every step, "
                   "thinned for swarms to stay under 10 million rows")
      ->check(kAtLeastOne);
  run_app->add_option("--format", run.format, "trajectory file formats: csv, hdf5 (trajectory.h5) or csv,hdf5")
      ->capture_default_str();
  run_app->add_flag("--quiet,-q", run.quiet, "errors only: no progress, no list of files, no verdicts or warnings");
  run_app->add_flag("--fail-on-collision", run.fail_on_collision, "exit with status 3 when anything touched");
  run_app->add_flag("!--no-plots", run.plots, "skip the figures (trajectories.png, positions.png, ...)");
  run_app->add_flag("--svg", run.svg, "also write each figure as SVG (trajectories.svg, ...) beside its PNG");
  run_app->add_flag("--pdf", run.pdf, "each figure also as PDF (vector, for LaTeX and papers)");
  run_app->add_flag("--unwrap-angles", run.unwrap_angles, "plot headings unwrapped, not wrapped to (-pi, pi]");
  run_app->add_flag("--frames", run.frames, "write frames/frame_NNNNNN.png");
  run_app->add_flag("--video", run.video, "write video.mp4 (H.264)");
  run_app->add_option("--fps", run.fps, "frames per second of frames and video (up to 240)")
      ->check(positive_number(240.0));
  run_app->add_option("--speed", run.speed, "simulated seconds per video second")->check(positive_number(1e308));
  add_figure_options(run_app, run.size, run.dpi, run.font_scale);

  CheckArgs check;
  CLI::App* check_app = app.add_subcommand("check", "validate a world file and exit");
  add_world_options(check_app, check, "override a world key (repeatable)");

  GraphArgs graph;
  CLI::App* graph_app =
      app.add_subcommand("graph", "analyze the world's communication graph (Laplacian, spectrum, consensus)");
  add_world_options(graph_app, graph, "override a world key (repeatable)");
  graph_app->add_flag("--json", graph.json, "print JSON (the summary's graph and prediction blocks)");

  SweepArgs sweep;
  CLI::App* sweep_app = app.add_subcommand(
      "sweep",
      "run a study: every combination of the --vary keys' values, once per --seeds seed (serially, in a --shard, or "
      "under mpirun); each run's outputs, sweep.csv, sweep_stats.csv, sweep.png, compare_*.png");
  add_world_options(sweep_app, sweep, "override a world key in every run (repeatable)");
  sweep_app
      ->add_option("--vary", sweep.vary,
                   "KEY=V1,V2,...: any YAML values, split at commas outside brackets, e.g. "
                   "'obstacles[0].center=[3,3],[5,5]'; repeat for a grid (default: the world's sweep)")
      ->allow_extra_args(false);
  sweep_app
      ->add_option("--labels", sweep.labels,
                   "names of the values, a,b,...; the k-th --labels names the k-th key's (default: the values)")
      ->allow_extra_args(false);
  sweep_app->add_option("--seeds", sweep.seeds, "run every grid point once per seed: FIRST:LAST or S1,S2,...");
  sweep_app->add_option("--shard", sweep.shard,
                        "I/N: only runs I, I+N, I+2N, ... (a job array's task); join the shards with swarmbox merge");
  sweep_app->add_flag("--summary-only", sweep.summary_only, "no per-run folders: the study's own files only");
  sweep_app->add_flag("--resume", sweep.resume, "go on with the unfinished study in DIR.partial");
  add_figure_options(sweep_app, sweep.size, sweep.dpi, sweep.font_scale);
  sweep_app->add_flag("--svg", sweep.svg, "every figure also as SVG");
  sweep_app->add_flag("--pdf", sweep.pdf, "each figure also as PDF (vector, for LaTeX and papers)");
  sweep_app->add_option("--out", sweep.out, "output folder (default: renders/<world file stem>/)");
  sweep_app->add_option("-j,--jobs", sweep.jobs, "runs at once on this machine (the files are the serial study's)")
      ->check(kAtLeastOne)
      ->capture_default_str();
  sweep_app->add_flag("--quiet,-q", sweep.quiet, "errors only: no progress, no table, no list of files");

  MergeArgs merge;
  CLI::App* merge_app =
      app.add_subcommand("merge", "join the folders of a study's shards into the files one whole run writes");
  merge_app->add_option("folders", merge.folders, "the shards' output folders")->required();
  merge_app->add_option("--out", merge.out, "output folder")->required();
  add_figure_options(merge_app, merge.size, merge.dpi, merge.font_scale);
  merge_app->add_flag("--svg", merge.svg, "each figure also as SVG");
  merge_app->add_flag("--pdf", merge.pdf, "each figure also as PDF (vector, for LaTeX and papers)");
  merge_app->add_option("--plugin", merge.plugins, "a shared library whose controllers the study's world names");
  merge_app->add_flag("--quiet,-q", merge.quiet, "errors only: no list of files");

  CompareArgs compare;
  CLI::App* compare_app = app.add_subcommand("compare", "draw runs together from their output folders (compare_*.png)");
  compare_app
      ->add_option("runs", compare.runs, "run output folders (each with world.yaml, summary.json, trajectory.csv)")
      ->required();
  compare_app->add_option("--out", compare.out, "output folder")->required();
  compare_app->add_option("--labels", compare.labels, "names of the runs in legends, a,b,... (default: folder names)");
  add_figure_options(compare_app, compare.size, compare.dpi, compare.font_scale);
  compare_app->add_flag("--svg", compare.svg, "each figure also as SVG");
  compare_app->add_flag("--pdf", compare.pdf, "each figure also as PDF (vector, for LaTeX and papers)");
  compare_app->add_option("--plugin", compare.plugins, "a shared library whose controllers the runs' worlds name");
  compare_app->add_flag("--quiet,-q", compare.quiet, "errors only: no list of files");

  ReportArgs report;
  CLI::App* report_app = app.add_subcommand(
      "report", "one lab report (PDF or HTML) of run and sweep folders: title, equations, parameters, figures, notes");
  report_app->add_option("folders", report.folders, "run and sweep output folders, in the report's order")->required();
  report_app->add_option("--out", report.out,
                         "FILE.pdf or FILE.html, or a folder (default: here), named BE_<lab>_<AUTHORS>.pdf when authors are given");
  report_app->add_option("--config", report.config,
                         "report.yaml: title, authors, course, date, notes, lab (default: one in or beside the folders)");
  report_app->add_option("--plugin", report.plugins, "a shared library or Python file registering laws the worlds name");
  report_app->add_flag("--quiet,-q", report.quiet, "errors only");

  TestArgs test;
  CLI::App* test_app = app.add_subcommand(
      "test", "run every world with an expect: block under the paths, judge each against its checks (exit 1 if any fails)");
  test_app->add_option("paths", test.paths, "world files and folders (searched recursively for *.yaml)")->required();
  test_app->add_option("--set", test.sets, "override a key in every world (repeatable)")->take_all();
  test_app->add_option("--plugin", test.plugins, "a shared library or Python file registering laws the worlds name");
  test_app->add_option("-j,--jobs", test.jobs, "scenarios run at once (default: the machine's cores)")
      ->check(kAtLeastOne)
      ->default_str("");  // 0 stands for "the cores": no "=0" in the help
  test_app->add_option("-k", test.pattern,
                       "only the scenarios whose id (FILE, or FILE [seed S]) or world name contains PATTERN");
  test_app->add_option("--junit", test.junit, "write a JUnit XML report (GitLab, Jenkins, GitHub test reporters)");
  test_app->add_option("--out", test.out, "keep each failing scenario's outputs (figures, report.html) here");
  test_app->add_flag("--video-on-failure", test.video_on_failure, "with --out: a failing scenario's video too");
  test_app->add_option("--max-memory", test.max_memory, "memory a run may use, e.g. 8G");
  test_app->add_flag("--quiet,-q", test.quiet, "print only failures and the totals");

  // an empty list says nothing: repeatable options show no default
  // "" names no folder, file, seed or key: refused as given, never read as "not given" (--out ''
  // fell back to renders/<world>); -k '' selects everything, as pytest's does
  const CLI::Validator not_empty(
      [](std::string& value) { return value.empty() ? std::string("must not be empty") : std::string(); }, "");
  for (CLI::App* sub : {run_app, check_app, graph_app, sweep_app, merge_app, compare_app, test_app, report_app})
    for (CLI::Option* o : sub->get_options()) {
      if (o->get_default_str() == "[]") o->default_str("");
      if (o->get_type_size_max() > 0 && o->get_name() != "-k") o->check(not_empty);
    }
  std::string shell;
  CLI::App* completion_app = app.add_subcommand("completion", "print the shell completion script (bash)");
  completion_app->add_option("shell", shell, "the shell")->check(CLI::IsMember({"bash"}))->required();
  completion_app->group("");  // hidden from --help: packagers run it, users source what it wrote

  // every argument may end up in a JSON, HTML or SVG output (paths, labels, values): refuse what is
  // not UTF-8 before anything runs, not when the outputs are written
  for (int k = 1; k < argc; ++k)
    if (find_invalid_utf8(argv[k]).offset) {
      std::cerr << "error: argument " << k << " is not UTF-8 text; swarmbox writes its arguments into its outputs\n";
      return kBadInput;
    }
  if (const std::vector<std::string> names = command_names(app);
      argc > 1 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end())
    return unknown_command(names, argv[1]);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (dynamic_cast<const CLI::ExtrasError*>(&e))
      if (const std::string hint = unknown_option(app, argc, argv); !hint.empty()) {
        std::cerr << "error: " << hint << "\n";
        return kBadInput;
      }
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  if (*completion_app) {
    std::cout << bash_completion(app);
    return kOk;
  }
  const int status = *run_app       ? run_command(run)
                     : *graph_app   ? graph_command(graph)
                     : *sweep_app   ? sweep_command(sweep)
                     : *compare_app ? compare_command(compare)
                     : *merge_app   ? merge_command(merge)
                     : *test_app    ? test_command(test)
                     : *report_app  ? report_command(report)
                                    : check_command(check);
  release_python_plugins();  // --plugin laws.py: its laws go while the interpreter is there
  return status;
}

}  // namespace swarmbox::cli
