#pragma once
// A study: one world, its --sets, a grid of keys × seeds — a numbered list of runs. Run i is a grid
// point and a seed (the first key varies slowest, the seed fastest), and its outcome is one row of
// sweep.csv. Every executor (serial, a shard, MPI ranks, a resumed study) runs some of the numbered
// runs and hands their rows back; rows join in run order, so the outputs never depend on which
// executor ran them, or in what order.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/world_files/world_loader.hpp"
#include "swarmbox/simulation.hpp"

namespace swarmbox {

/// Which outcome metrics a study's runs have: decided by the runs' main analysis (analysis_plan.hpp).
enum class StudyKind { navigation, consensus, flocking, other };

/// The columns each of the world's own metrics (`metrics:`) gives sweep.csv: NAME_final, ...
inline constexpr const char* kMetricStatistics[] = {"final", "mean", "min", "max"};

/// One outcome column of sweep.csv (and its statistics in sweep_stats.csv).
struct Metric {
  std::string name;   ///< the column, e.g. time_to_consensus
  std::string title;  ///< for axes, e.g. "time to consensus [s]"
  bool flag = false;  ///< true/false cells; statistics treat them as 0/1 (a proportion)
  bool nonnegative = false;  ///< never below 0 (a count, a distance, a time): its interval is cut at 0
  bool count = false;        ///< a whole number of things (robots, episodes, components)
  /// Cells a run writes together: 0, written by every run that did not fail; 1, its analysis's (all
  /// blank where the analysis did not run); 2 + k, the world's k-th own metric. Within a written
  /// group, flags and counts are never blank: a reader of a hand-edited row can tell.
  std::size_t group = 0;
};

/// What run i of a study is.
struct StudyRun {
  std::size_t index = 0;
  std::size_t grid_point = 0;
  std::vector<std::size_t> values;    ///< the value's place in each axis
  std::optional<std::uint64_t> seed;  ///< the study's seed; unset: the world's own
  std::vector<Override> overrides;    ///< the study's --sets, then each axis's value, then the seed
  std::string label;                  ///< the axes' labels, and the seed: for legends
  std::string folder;                 ///< "<index>_<label>": its outputs, inside the study's folder
};

/// A failure outside the world and its law (the disk, permissions, memory, a lost rank): not one
/// run's outcome but the study's end. The study stops, keeping its journal for --resume.
class StudyFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a run concluded: one row of sweep.csv.
struct StudyRow {
  std::size_t index = 0;
  std::string seed;                  ///< the seed the run used (its world's, when the study sets none)
  std::vector<std::string> metrics;  ///< one cell per Study::metrics(); empty where none applies
  std::string error;                 ///< why the run failed (its metrics are empty then)
  std::string verdict;               ///< the controller's one-line verdict, as `swarmbox run` prints it
  bool has_folder = false;           ///< its outputs were written in StudyRun::folder
  // not in sweep.csv (not reproducible): in sweep_timing.csv
  double wall_seconds = 0.0;
  int rank = 0;
};

class Study {
 public:
  /// Reads the world file, and loads the first grid point (WorldError when it does not load).
  Study(std::string world_file, std::vector<Override> sets, StudySpec spec);
  /// The same study from its description (study.json: the world's text travels with it).
  /// The study a study.json describes; std::invalid_argument naming `file` when it is not one.
  static Study from_description(const Json& description, const std::filesystem::path& file);

  const StudySpec& spec() const { return spec_; }
  const std::string& world_file() const { return world_file_; }
  const std::vector<Override>& sets() const { return sets_; }
  /// The world with the --sets only (no axis value, no seed): name and YAML for the study's files.
  const World& base() const { return base_; }
  StudyKind kind() const { return kind_; }
  const std::vector<Metric>& metrics() const { return metrics_; }
  /// The world's own metrics (`metrics:` of the first grid point), then those its law declares
  /// (Controller::metric_names): each four columns of metrics().
  const std::vector<std::string>& user_metrics() const { return user_metrics_; }

  std::size_t size() const { return grid_points_ * seeds_per_point(); }
  std::size_t grid_points() const { return grid_points_; }
  std::size_t seeds_per_point() const { return spec_.seeds.empty() ? 1 : spec_.seeds.size(); }
  /// Every value of the axis is a number: a numeric axis (else categorical, by the labels).
  bool numeric(std::size_t axis) const { return numeric_[axis]; }
  /// The value's place on its axis: the number, or its position when the axis is categorical.
  double x(std::size_t axis, std::size_t value) const;
  std::string value_label(std::size_t axis, std::size_t value) const;

  StudyRun run(std::size_t index) const;
  /// The world of run i (WorldError when that grid point does not load).
  World world(std::size_t index) const;
  /// Loads every grid point with its first seed, so a bad value costs nothing: WorldError naming it.
  void validate() const;

  /// study.json: the world file and its text, the --sets, the axes, the seeds, the number of runs.
  Json description() const;

  std::string csv_header() const;
  std::string csv_line(const StudyRow& row) const;
  /// Reads back a line csv_line wrote; std::invalid_argument when it is not one of this study's runs.
  StudyRow parse_csv_line(const std::string& line) const;

 private:
  void check_metric_cells(const StudyRow& row, const std::string& run) const;
  bool seed_swept() const;
  Study(std::string world_file, std::string world_text, std::vector<Override> sets, StudySpec spec);
  static Study from_json(const Json& description);
  std::string world_file_, world_text_;
  std::vector<Override> sets_;
  StudySpec spec_;
  World base_;
  StudyKind kind_ = StudyKind::other;
  std::vector<Metric> metrics_;
  std::vector<std::string> user_metrics_;
  std::vector<bool> numeric_;
  std::vector<std::vector<double>> numbers_;
  std::size_t grid_points_ = 1;
};

struct RunStudyOptions {
  std::filesystem::path folder;  ///< the study's folder; empty: write no run outputs
  OutputOptions outputs;         ///< what each run writes into folder/StudyRun::folder
  const std::atomic<bool>* cancel = nullptr;
  RunResult* result = nullptr;  ///< where to keep the whole result, when wanted
  World* world = nullptr;       ///< where to keep the run's world, when wanted
};

/// Runs run i of the study. A run that fails (a blow-up, a world that does not load, the law's own
/// exception) gives a row with its error; an interruption (RunCancelled) is thrown, and so is a
/// failure outside the world (StudyFailure: its outputs cannot be written, memory runs out).
StudyRow run_study_run(const Study& study, std::size_t index, const RunStudyOptions& options = {});

/// The CSV field: quoted when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& text);
/// A CSV line split into fields (quotes undone).
std::vector<std::string> split_csv_line(const std::string& line);

/// One record of a CSV text: it ends at a newline outside quotes (a label, a value or an error
/// may hold newlines), so it may span lines; `line` is the line it starts on, from 1.
struct CsvRecord {
  std::string text;
  std::size_t line = 0;
};
/// The records of a CSV text, header first. What follows the last newline (a record torn by a stop
/// while writing it, or a file whose end was edited) is `unterminated`, not a record.
struct CsvRecords {
  std::vector<CsvRecord> records;
  std::string unterminated;
};
CsvRecords split_csv_records(const std::string& text);

}  // namespace swarmbox
