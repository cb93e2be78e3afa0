#pragma once
// A study run in this process, its results kept (the library's way to a sweep: `swarmbox sweep`
// runs the same runs through study_executor.hpp, keeping only their rows). Each variant is the
// world with `--set KEY=VALUE` for every key (VALUE any YAML: a number, a point, a name, a whole
// block) and the seed, validated like any world, and keeps its full outputs in its own folder,
// <index>_<label>/.
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swarmbox/cancel.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/world_files/world_loader.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/study/study.hpp"

namespace swarmbox {

struct SweepRow {
  std::string value;   ///< the first key's value, as given (YAML)
  std::string label;   ///< for legends: the keys' labels (and the seed)
  std::string folder;  ///< the variant's outputs, relative to the sweep's folder: "<index>_<label>"
  double x = 0.0;      ///< the first key's value as a number, or its position when it is categorical
  World world;
  RunResult result;
  StudyRow row;  ///< what sweep.csv says of it
};

struct Sweep {
  std::shared_ptr<const Study> study;
  std::vector<SweepRow> rows;
  bool numeric = true;  ///< the first key's values are all numbers: a numeric axis
};

/// Parses --vary KEY=V1,V2,...: the values are split at the commas outside brackets, braces and
/// quotes, so points ([3, 3],[5, 5]) and blocks ({type: graph, named: path},{...}) are values.
/// `labels` ("a,b,..."), when not empty, names them. Throws WorldError for an empty value, an
/// unbalanced bracket or a label count that does not match.
SweepSpec parse_vary(const std::string& text, const std::string& labels = "");

/// The folder name of run `index` of `count`: zero-padded index, the label made file-safe.
std::string variant_folder(std::size_t index, std::size_t count, const std::string& label);

struct SweepOptions {
  OutputOptions outputs;                        ///< what every variant writes
  std::function<void(std::size_t)> on_variant;  ///< called before variant i runs
  const std::atomic<bool>* cancel = nullptr;    ///< checked before every step: RunCancelled when raised
};

/// Runs every run of the study, writing its outputs into folder/<SweepRow::folder> (nothing is
/// written when `folder` is empty).
Sweep run_sweep(const std::string& world_file, const std::vector<Override>& overrides, const StudySpec& spec,
                const std::filesystem::path& folder = {}, const SweepOptions& options = {});

/// sweep.csv of the sweep (study_outputs.hpp's study_csv).
std::string sweep_csv(const Sweep& sweep);

}  // namespace swarmbox
