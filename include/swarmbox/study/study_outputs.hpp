#pragma once
// A study's own files, from its rows alone (never from results in memory), so a serial run, MPI
// ranks, merged shards and a resumed study write the same bytes: sweep.csv (one row per run),
// sweep_stats.csv (one row per grid point: each metric's n, mean, std, min, max and 95% interval
// across seeds), sweep.png (and a heat map for two numeric keys), the compare figures of small
// studies, study.json, summary.json, report.html, and sweep_timing.csv (wall times: the one file
// that differs between runs).
#include <filesystem>
#include <string>
#include <vector>

#include "swarmbox/cancel.hpp"
#include "swarmbox/study/statistics.hpp"
#include "swarmbox/study/study.hpp"
#include "swarmbox/study/study_journal.hpp"

namespace swarmbox {

/// One grid point's runs, summarised metric by metric (Study::metrics() order).
struct GridPointStats {
  std::size_t grid_point = 0;
  std::vector<std::size_t> values;  ///< the value's place in each axis
  std::string label;                ///< the axes' labels
  std::size_t runs = 0, failed = 0;
  std::vector<Spread> metrics;
  /// the metric's summary, or nullptr when the study has no such column
  const Spread* find(const Study& study, const std::string& metric) const;
};

/// `rows` in run order, any subset of the study's runs.
std::vector<GridPointStats> grid_statistics(const Study& study, const std::vector<StudyRow>& rows);

/// Why a metric has no value at a grid point: "never", "n/a", "blocked by contact", "failed".
std::string missing_reason(const Study& study, const GridPointStats& point, const std::string& metric);

std::string study_csv(const Study& study, const std::vector<StudyRow>& rows);
std::string study_stats_csv(const Study& study, const std::vector<GridPointStats>& stats);
std::string study_timing_csv(const std::vector<StudyRow>& rows);
/// The study's summary.json: the study, its failures, and every grid point's statistics.
Json study_summary_json(const Study& study, const std::vector<StudyRow>& rows,
                        const std::vector<GridPointStats>& stats);

/// The metrics a table, a line figure and a heat map show for this kind of study.
std::vector<std::string> headline_metrics(const Study& study);

/// The table the terminal and report.html show: one line per grid point (mean, and ± the 95%
/// interval's half width when there are several seeds); the header first.
std::vector<std::vector<std::string>> study_table(const Study& study, const std::vector<GridPointStats>& stats);
/// What a cell of that table holds, said under it (over several seeds: mean ± half-width, n); "" for one seed.
std::string study_table_note(const Study& study);
/// The subtitle of a study's compare_*.png: "4 runs of NAME, network varied".
std::string study_compare_subtitle(const Study& study, std::size_t runs);

struct StudyOutputOptions {
  int width = 1280, height = 720;
  double dpi = 100.0, font_scale = 1.0;  ///< as OutputOptions' (output_options.hpp)
  bool svg = false;
  bool pdf = false;
  std::size_t compare_up_to = 12;  ///< compare figures only for studies of at most this many runs
};

/// Writes every file of a whole study into `folder` (an OutputTransaction's folder); returns the
/// files written. `rows` must hold every run, in run order.
std::vector<std::filesystem::path> write_study_outputs(const Study& study, const std::vector<StudyRow>& rows,
                                                       const std::filesystem::path& folder,
                                                       const StudyOutputOptions& options, CancelFlag cancel = {});



}  // namespace swarmbox
