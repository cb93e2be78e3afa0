#pragma once
// What `swarmbox report` reads of each folder it is given: a run (world.yaml, summary.json, its
// figures) or a sweep (its base world, sweep.csv, its own figures, and each run's folder).
#include <filesystem>
#include <string>
#include <vector>

#include "swarmbox/study/run_folder.hpp"

namespace swarmbox {

struct ReportSource {
  std::filesystem::path folder;
  bool sweep = false;
  World world;   ///< the run's world, or the sweep's base world
  Json summary;  ///< the run's summary.json (a sweep's runs have their own, in `runs`)
  /// the folder's PNG figures (file names), in the order the run or sweep draws them
  std::vector<std::string> figures;
  /// a sweep: sweep.csv's header and rows, and each run, in sweep.csv's order
  std::vector<std::string> table_header;
  std::vector<std::vector<std::string>> table_rows;
  std::vector<std::string> swept_keys;  ///< the sweep's keys ("network")
  std::vector<std::string> swept_values;  ///< each key's values as its labels name them ("K4, C4")
  std::size_t seeds = 0;                  ///< seeds per grid point (0: the world's own, once)
  /// sweep_stats.csv (per grid point: mean, interval) when the sweep ran several seeds
  std::vector<std::string> stats_header;
  std::vector<std::vector<std::string>> stats_rows;
  struct Run {
    std::string label;
    RunOnDisk run;  ///< world and summary (no trajectory)
    std::vector<std::string> figures;
  };
  std::vector<Run> runs;
};

/// Reads a run folder or a sweep folder. Throws std::invalid_argument naming the folder and the
/// file when one is missing or does not read.
ReportSource read_report_source(const std::filesystem::path& folder);

/// The PNG figures in a folder (not frames/), in the order runs and sweeps write them.
std::vector<std::string> figures_in(const std::filesystem::path& folder);

}  // namespace swarmbox
