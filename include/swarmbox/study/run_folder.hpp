#pragma once
// A run read back from its folder — world.yaml, summary.json, trajectory.csv, metrics.csv — so runs
// written earlier (by `run`, `sweep`, Python or user code) can be drawn together.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

struct RunOnDisk {
  std::filesystem::path folder;
  World world;    ///< from world.yaml
  Json summary;   ///< summary.json
  Record record;  ///< trajectory.csv (or trajectory.h5 without it), at most `max_samples` evenly spaced times (first and last kept)
  /// metrics.csv by column ("t", "disagreement", ...); empty when the run has none
  std::map<std::string, std::vector<double>> metrics;
};

/// Reads a run folder. Throws std::invalid_argument naming the folder and the file when one is
/// missing or does not read (e.g. a folder written before runs kept world.yaml).
RunOnDisk read_run_folder(const std::filesystem::path& folder, std::size_t max_samples = 2000);

/// world.yaml and summary.json only, checked as read_run_folder checks them (the record is empty):
/// what a report needs of a run, whatever the size of its trajectory.
RunOnDisk read_run_header(const std::filesystem::path& folder);

/// summary.json, `trajectory` (the folder's trajectory.csv or trajectory.h5) and metrics.csv checked
/// row by row as read_run_folder checks them, with the robots and steps summary.json gives and
/// without loading world.yaml (whose law may be one only its author has registered): what
/// sb.load_run checks before it reads the files whole. Returns the robots per step.
std::size_t check_run_files(const std::filesystem::path& folder, const std::filesystem::path& trajectory);

}  // namespace swarmbox
