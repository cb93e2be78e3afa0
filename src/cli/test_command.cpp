// swarmbox test PATH...: every world under the paths with an `expect:` block, run once per seed of
// the block, in parallel (-j), each judged against its checks. One line per scenario in the
// order of the files (whatever finishes first), then "N passed, N failed, N skipped"; --junit
// writes the report CI systems read, --out keeps each failing scenario's outputs.
#include <algorithm>

#include <nlohmann/json.hpp>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli.hpp"
#include "commands.hpp"
#include "interrupts.hpp"
#include "plugins.hpp"
#include "python_plugins.hpp"
#include "swarmbox/analysis/expectations.hpp"
#include "swarmbox/outputs/atomic_file.hpp"
#include "swarmbox/outputs/junit_xml.hpp"
#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/outputs/verdicts.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/sim/resources.hpp"
#include "swarmbox/simulation.hpp"

namespace swarmbox::cli {
namespace fs = std::filesystem;
namespace {

// The world files under the paths: a file as given, a folder's *.yaml and *.yml, recursively, sorted.
std::vector<std::string> world_files(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::recursive_directory_iterator(p, ec)) {
        const std::string ext = entry.path().extension().string();
        if (entry.is_regular_file(ec) && (ext == ".yaml" || ext == ".yml")) found.push_back(entry.path().string());
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(p, ec)) {
      files.push_back(p);
    } else {
      throw WorldError(p, 0, 0, "", "no such file or folder");
    }
  }
  return files;
}

struct Scenario {
  std::string file;
  std::optional<std::uint64_t> seed;  // the expect block's; unset: the world's own
  std::string name, folder;
};

OutputOptions failure_outputs(const TestArgs& args) {
  OutputOptions o;
  o.video = args.video_on_failure;
  return o;
}

// Runs one scenario: its world with the --sets and its seed, judged against its checks.
ScenarioReport run_scenario(const Scenario& s, const TestArgs& args, const fs::path& out_folder,
                            std::mutex& writing) {
  const auto start = std::chrono::steady_clock::now();
  ScenarioReport report;
  report.file = s.file;
  report.name = s.name;
  try {
    WorldArgs w;
    w.world = s.file;
    w.sets = args.sets;
    if (s.seed) w.sets.push_back("seed=" + std::to_string(*s.seed));
    const World world = load_world(w.world, overrides(w));
    report.seed = std::to_string(world.seed);
    check_resources(world, nullptr);
    Simulation sim = out_folder.empty() ? Simulation(world) : Simulation(world, failure_outputs(args));
    RunOptions run;
    run.cancel = InterruptGuard::flag();
    sim.run(run);
    const RunResult result = sim.result();
    report.checks = check_expectations(world, result);
    report.verdicts = run_verdicts(world, result);
    report.unchecked = unchecked_outcomes(world, result);
    if (!report.passed() && !out_folder.empty()) {
      const std::lock_guard<std::mutex> one_at_a_time(writing);  // one renderer at a time
      try {
        OutputTransaction into(out_folder / s.folder, {OutputKind::run, {}, true});
        sim.write_outputs(into, failure_outputs(args), CancelFlag(InterruptGuard::flag()));
      } catch (const RunCancelled&) {
        throw;
      } catch (const std::exception& e) {
        report.outputs_error = e.what();  // a FAIL stays a FAIL: only its outputs are lost
      }
    }
  } catch (const RunCancelled&) {
    throw;
  } catch (const std::exception& e) {
    report.error = e.what();
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

std::string line_of(const ScenarioReport& r) {
  std::ostringstream out;
  out << (r.skipped ? "skip " : !r.error.empty() ? "ERROR" : r.passed() ? "pass " : "FAIL ") << " " << r.name;
  if (!r.skipped) out << "  (" << std::fixed << std::setprecision(2) << r.seconds << " s)";
  if (!r.error.empty()) out << "\n      " << r.error;
  for (const CheckResult& c : r.checks)
    if (!c.passed) out << "\n      " << c.name << ": " << c.message;
  // a pass says what it did not hold the run to
  for (const std::string& u : r.unchecked) out << "\n      unchecked: " << u;
  return out.str();
}

bool selected(const std::string& pattern, const std::string& file, const std::string& name) {
  return pattern.empty() || file.find(pattern) != std::string::npos || name.find(pattern) != std::string::npos;
}

}  // namespace

int test_command(const TestArgs& args) {
  const InterruptGuard interrupts;
  const auto start = std::chrono::steady_clock::now();
  std::vector<ScenarioReport> skipped_reports;
  std::vector<Scenario> scenarios;
  std::size_t deselected = 0;
  std::unique_ptr<OutputTransaction> out;
  const int loaded = with_exit_status([&] {
    std::vector<fs::path> inputs(args.paths.begin(), args.paths.end());
    inputs.insert(inputs.end(), args.plugins.begin(), args.plugins.end());
    // --junit is checked before anything runs: never over an input, never into a folder that is
    // replaced whole (--out's, a run's), never into a folder that is not there
    if (!args.junit.empty())
      check_output_file(args.junit,
                        {"a JUnit report", inputs, args.out.empty() ? std::vector<fs::path>{} : std::vector<fs::path>{args.out},
                         is_junit_report},
                        "--junit");
    set_memory_limit(args.max_memory.empty() ? 0.0 : parse_bytes(args.max_memory));
    load_plugins(args.plugins);
    std::vector<Override> sets;
    for (const std::string& s : args.sets) sets.push_back(parse_override(s));
    // every world loads before anything runs: a bad file is bad input, whatever else passes
    std::size_t bad = 0;
    for (const std::string& file : world_files(args.paths)) {
      std::optional<World> world;
      try {
        world = load_world(file, sets);
      } catch (const WorldError& e) {
        std::cerr << "error: " << e.what() << "\n";
        ++bad;
        continue;
      }
      if (!world->expect) {
        if (!selected(args.pattern, file, world->name)) {
          ++deselected;
          continue;
        }
        ScenarioReport skip;
        skip.file = skip.name = file;
        skip.skipped = true;
        skipped_reports.push_back(skip);
        continue;
      }
      // -k picks scenarios, as pytest picks test ids: "crowded.yaml[seed 3]" by its seed too
      const std::vector<std::uint64_t>& seeds = world->expect->seeds;
      for (std::size_t k = 0; k < std::max<std::size_t>(1, seeds.size()); ++k) {
        Scenario s;
        s.file = file;
        if (!seeds.empty()) s.seed = seeds[k];
        s.name = file + (seeds.empty() ? "" : "[seed " + std::to_string(seeds[k]) + "]");
        if (!selected(args.pattern, s.name, world->name)) {
          ++deselected;
          continue;
        }
        s.folder = std::to_string(scenarios.size()) + "_" + fs::path(file).stem().string() +
                   (seeds.empty() ? "" : "_seed_" + std::to_string(seeds[k]));
        scenarios.push_back(s);
      }
    }
    if (bad > 0)
      throw WorldError(std::to_string(bad) + " world file" + (bad == 1 ? "" : "s"), "", "did not load: nothing was run");
    if (scenarios.empty()) {
      // as pytest: nothing collected is no success (a CI job pointed at the wrong folder, or at
      // worlds none of which says what to expect)
      std::string where;
      for (const std::string& p : args.paths) where += (where.empty() ? "" : ", ") + p;
      std::cout << "no world to test in " << where
                << (!skipped_reports.empty()
                        ? " (" + std::to_string(skipped_reports.size()) + " world" + (skipped_reports.size() == 1 ? "" : "s") +
                              " without an expect: block)"
                        : deselected > 0 ? " (" + std::to_string(deselected) + " deselected by -k)"
                                         : std::string(" (no *.yaml or *.yml)"))
                << "\n0 passed, 0 failed\n";
      return static_cast<int>(kNoTests);
    }
    if (!args.out.empty()) {
      out = std::make_unique<OutputTransaction>(args.out, OutputClaim{OutputKind::test_report, inputs});
    }
    return static_cast<int>(kOk);
  });
  if (loaded != kOk) return loaded;

  return with_exit_status([&] {
    // the scenarios over the workers; each report printed once those before it are
    const std::size_t jobs =
        std::max<std::size_t>(1, std::min<std::size_t>(args.jobs > 0 ? static_cast<std::size_t>(args.jobs)
                                                                     : std::thread::hardware_concurrency(),
                                                       scenarios.size()));
    std::vector<std::optional<ScenarioReport>> reports(scenarios.size());
    std::exception_ptr stopped;
    std::mutex mutex, writing;
    std::condition_variable done;
    std::atomic<std::size_t> next{0};
    const fs::path folder = out ? out->folder() : fs::path();
    const PythonReleased python;  // the workers' Python laws take the GIL; this thread only waits
    std::vector<std::thread> workers;
    for (std::size_t w = 0; w < jobs && !scenarios.empty(); ++w)
      workers.emplace_back([&] {
        for (std::size_t k; (k = next++) < scenarios.size();) {
          std::optional<ScenarioReport> r;
          std::exception_ptr failure;
          try {
            r = run_scenario(scenarios[k], args, folder, writing);
          } catch (...) {
            failure = std::current_exception();
            next = scenarios.size();  // an interruption: the others stop too
          }
          const std::lock_guard<std::mutex> lock(mutex);
          if (failure && !stopped) stopped = failure;
          reports[k] = r ? std::move(r) : ScenarioReport{};
          done.notify_all();
        }
      });
    std::size_t passed = 0, failed = 0;
    for (std::size_t k = 0; k < scenarios.size(); ++k) {
      std::unique_lock<std::mutex> lock(mutex);
      done.wait(lock, [&] { return reports[k].has_value() || stopped; });
      if (stopped) break;
      const ScenarioReport& r = *reports[k];
      (r.passed() ? passed : failed) += 1;
      if (!args.quiet || !r.passed()) std::cout << line_of(r) << "\n" << std::flush;
    }
    for (std::thread& t : workers) t.join();
    if (stopped) std::rethrow_exception(stopped);

    std::vector<ScenarioReport> all;
    for (auto& r : reports) all.push_back(*r);
    all.insert(all.end(), skipped_reports.begin(), skipped_reports.end());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!args.junit.empty()) write_file_atomically(args.junit, junit_xml(all, seconds));
    std::size_t unkept = 0;
    for (const ScenarioReport& r : all)
      if (!r.outputs_error.empty()) {
        if (unkept++ == 0) std::cerr << "error: cannot keep the outputs of " << r.name << ": " << r.outputs_error << "\n";
      }
    if (unkept > 0) {
      // the verdicts stand; a folder missing a failure's outputs is not committed as if whole
      std::cout << passed << " passed, " << failed << " failed\n";
      std::cerr << "the outputs of " << unkept << " failing scenario" << (unkept == 1 ? "" : "s") << " could not be kept: "
                << args.out << " is as it was\n";
      return static_cast<int>(kFailure);
    }
    if (out) {
      Json summary{{"passed", passed}, {"failed", failed}, {"skipped", skipped_reports.size()}};
      write_file_atomically(out->folder() / "tests.json", Json{{"tests", summary}}.dump(2) + "\n");
      write_file_atomically(out->folder() / "junit.xml", junit_xml(all, seconds));
      out->commit();
    }
    std::cout << passed << " passed, " << failed << " failed";
    if (!skipped_reports.empty()) std::cout << ", " << skipped_reports.size() << " skipped";
    if (deselected > 0) std::cout << ", " << deselected << " deselected";
    std::cout << "\n";
    return static_cast<int>(failed > 0 ? kFailure : kOk);
  });
}

}  // namespace swarmbox::cli
