#pragma once
// Writing a comparison of runs: the compare figures of compare_figures.hpp into a folder, beside a
// summary.json naming the runs. `swarmbox compare` and every sweep write through here.
#include <filesystem>
#include <string>
#include <vector>

#include "swarmbox/cancel.hpp"
#include "swarmbox/study/run_folder.hpp"

namespace swarmbox {

struct CompareOptions {
  int width = 1280, height = 720;  ///< pixels; small multiples grow taller as they need
  double dpi = 100.0, font_scale = 1.0;  ///< as OutputOptions' (output_options.hpp)
  bool svg = false;                ///< each figure also as SVG
  bool pdf = false;                ///< each figure also as PDF
  std::string subtitle;            ///< under every title; empty: what the runs share
};

/// The labels runs get unless told: their folder names.
std::vector<std::string> default_labels(const std::vector<RunOnDisk>& runs);

/// Splits "a,b,c" into labels; throws std::invalid_argument unless there is one per run.
std::vector<std::string> parse_labels(const std::string& text, std::size_t runs);

/// Draws the runs together into `folder` (written as it is: callers hand in an OutputTransaction's
/// folder); returns the files written.
std::vector<std::filesystem::path> write_comparison(const std::vector<RunOnDisk>& runs,
                                                    const std::vector<std::string>& labels,
                                                    const std::filesystem::path& folder, const CompareOptions& options,
                                                    CancelFlag cancel = {});

/// The comparison's own summary.json: the kind, and each run's label, folder and outcome in brief.
Json comparison_json(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels);

}  // namespace swarmbox
