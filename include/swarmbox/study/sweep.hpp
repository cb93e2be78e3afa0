#pragma once
// A family of runs: one world, one key, a list of values (`swarmbox sweep`). Each variant is the
// world with `--set KEY=VALUE` (VALUE any YAML: a number, a point, a name, a whole block), validated
// like any world, and keeps its full outputs in its own folder, <index>_<label>/.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "swarmbox/cancel.hpp"
#include "swarmbox/io/output_options.hpp"
#include "swarmbox/io/world_loader.hpp"
#include "swarmbox/simulation.hpp"

namespace swarmbox {

struct SweepRow {
  std::string value;   ///< as given (YAML)
  std::string label;   ///< for legends and the axis: the world's sweep.labels, or the value
  std::string folder;  ///< the variant's outputs, relative to the sweep's folder: "<index>_<label>"
  double x = 0.0;      ///< the value as a number, or its position in the list when the sweep is categorical
  World world;
  RunResult result;
};

struct Sweep {
  SweepSpec spec;
  std::vector<SweepRow> rows;
  bool numeric = true;  ///< every value is a number: a numeric axis; otherwise a categorical one
};

/// Parses --vary KEY=V1,V2,...: the values are split at the commas outside brackets, braces and
/// quotes, so points ([3, 3],[5, 5]) and blocks ({type: graph, named: path},{...}) are values.
/// `labels` ("a,b,..."), when not empty, names them. Throws WorldError for an empty value, an
/// unbalanced bracket or a label count that does not match.
SweepSpec parse_vary(const std::string& text, const std::string& labels = "");

/// The folder name of variant `index` of `count`: zero-padded index, the label made file-safe.
std::string variant_folder(std::size_t index, std::size_t count, const std::string& label);

struct SweepOptions {
  OutputOptions outputs;                        ///< what every variant writes
  std::function<void(std::size_t)> on_variant;  ///< called before variant i runs
  const std::atomic<bool>* cancel = nullptr;    ///< checked before every step: RunCancelled when raised
};

/// Runs every variant, writing its outputs into folder/<SweepRow::folder> (nothing is written when
/// `folder` is empty).
Sweep run_sweep(const std::string& world_file, const std::vector<Override>& overrides, const SweepSpec& spec,
                const std::filesystem::path& folder = {}, const SweepOptions& options = {});

/// One row per variant: the value, its label and folder, the robot count, collisions, and the
/// controller's outcome (empty cells where a number does not apply, "never" is empty too).
std::string sweep_csv(const Sweep& sweep);

/// The sweep's own summary.json: key, values, labels, folders, and each variant's outcome in brief.
Json sweep_json(const Sweep& sweep);

}  // namespace swarmbox
