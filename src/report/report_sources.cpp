#include "swarmbox/report/report_sources.hpp"

#include <algorithm>
#include <stdexcept>

#include "swarmbox/outputs/output_folder.hpp"
#include "swarmbox/study/study.hpp"
#include "swarmbox/world_files/text_file.hpp"
#include "swarmbox/world_files/world_loader.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxTableBytes = std::size_t{64} << 20;

// The order a run (figures.cpp) and a sweep (compare_figures, sweep_figures) draw their figures in.
const std::vector<std::string>& drawing_order() {
  static const std::vector<std::string> order{
      "trajectories.png",         "positions.png",         "velocities.png",         "field.png",
      "disagreement.png",         "components.png",        "lattice.png",            "metrics.png",
      "filmstrip.png",            "compare_trajectories.png", "compare_positions.png", "compare_velocities.png",
      "compare_disagreement.png", "compare_metrics.png",   "sweep.png",              "sweep_heatmap.png"};
  return order;
}

[[noreturn]] void unreadable(const fs::path& folder, const std::string& why) {
  throw std::invalid_argument("cannot report " + folder.string() + ": " + why);
}

// The figures a folder's complete marker lists that are not there: a report without them would
// say less than the run drew, with nothing saying so
void check_figures_whole(const fs::path& folder) {
  const auto marker = read_folder_marker(folder);
  if (!marker || !marker->complete) return;
  std::vector<std::string> missing;
  std::error_code ec;
  for (const std::string& name : marker->files)
    if (fs::path(name).extension() == ".png" && !fs::is_regular_file(folder / name, ec)) missing.push_back(name);
  if (missing.empty()) return;
  std::string names;
  for (std::size_t k = 0; k < missing.size(); ++k)
    names += (k == 0 ? "" : k + 1 == missing.size() ? " and " : ", ") + missing[k];
  unreadable(folder, names + (missing.size() == 1 ? " is" : " are") +
                         " missing: the run wrote " + (missing.size() == 1 ? "it" : "them") +
                         " (its " + kFolderMarker + " lists " + (missing.size() == 1 ? "it" : "them") +
                         "), so a report would leave out what it drew; run it again");
}

// The records of a table the report reads, each split into its fields (a label may hold newlines)
std::vector<std::vector<std::string>> table_of(const fs::path& file, const char* what) {
  const CsvRecords text = split_csv_records(read_text_file(file, kMaxTableBytes, what));
  std::vector<std::vector<std::string>> rows;
  for (const CsvRecord& record : text.records) rows.push_back(split_csv_line(record.text));
  if (!text.unterminated.empty()) rows.push_back(split_csv_line(text.unterminated));
  return rows;
}

// A folder of swarmbox's that is not a run's or a sweep's: say what it is and what to give instead
void refuse_other_kinds(const fs::path& folder) {
  const auto marker = read_folder_marker(folder);
  if (marker && marker->kind == OutputKind::comparison) {
    std::string runs;
    try {
      const Json summary = Json::parse(read_text_file(folder / "summary.json", kMaxTableBytes, "the comparison's summary"));
      for (const Json& run : summary.at("comparison").at("runs"))
        runs += (runs.empty() ? "" : " ") + run.at("folder").get<std::string>();
    } catch (const std::exception&) {
      runs.clear();  // the advice below stands without the names
    }
    unreadable(folder, "a comparison (swarmbox compare's output), not a run or a sweep: give the run folders it "
                       "compared" + (runs.empty() ? std::string() : " (" + runs + ")") +
                       ", each a section of the report; a compare_*.png goes in the notes as a picture, "
                       "![](" + (folder / "compare_trajectories.png").generic_string() + ")");
  }
  if (marker && marker->kind == OutputKind::test_report)
    unreadable(folder, "swarmbox test's --out (the failing scenarios' outputs), not a run or a sweep: give one of "
                       "its scenario folders, or open its report.html");
}

}  // namespace

std::vector<std::string> figures_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(folder))
    if (e.is_regular_file() && e.path().extension() == ".png") names.push_back(e.path().filename().string());
  const auto rank = [](const std::string& name) {
    const auto& order = drawing_order();
    return static_cast<std::size_t>(std::find(order.begin(), order.end(), name) - order.begin());
  };
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a < b;
  });
  return names;
}

ReportSource read_report_source(const fs::path& folder) {
  if (!fs::is_directory(folder)) unreadable(folder, "not a folder (give a run's or a sweep's output folder)");
  ReportSource source;
  source.folder = folder;
  refuse_other_kinds(folder);
  check_figures_whole(folder);
  source.figures = figures_in(folder);
  if (!fs::exists(folder / "study.json")) {
    RunOnDisk run = read_run_header(folder);
    source.world = std::move(run.world);
    source.summary = std::move(run.summary);
    return source;
  }
  source.sweep = true;
  if (!fs::exists(folder / "world.yaml")) unreadable(folder, "the sweep has no world.yaml");
  source.world = load_world((folder / "world.yaml").string());
  try {
    const Json study = Json::parse(read_text_file(folder / "study.json", kMaxTableBytes, "the sweep's study.json"));
    for (const Json& axis : study.at("axes")) {
      source.swept_keys.push_back(axis.at("key").get<std::string>());
      const Json& named = axis.contains("labels") && !axis["labels"].empty() ? axis["labels"] : axis.at("values");
      std::string values;
      for (const Json& v : named) values += (values.empty() ? "" : ", ") + v.get<std::string>();
      source.swept_values.push_back(values);
    }
    if (study.contains("seeds")) source.seeds = study["seeds"].size();
  } catch (const Json::exception& e) {
    unreadable(folder, std::string("study.json does not read: ") + e.what());
  }
  if (fs::exists(folder / "summary.json"))
    source.summary = Json::parse(read_text_file(folder / "summary.json", kMaxTableBytes, "the sweep's summary"), nullptr, false);
  if (fs::exists(folder / "sweep_stats.csv") && source.seeds > 1) {
    std::vector<std::vector<std::string>> stats = table_of(folder / "sweep_stats.csv", "the sweep's statistics");
    if (!stats.empty()) {
      source.stats_header = std::move(stats.front());
      for (std::size_t r = 1; r < stats.size(); ++r)
        if (!(stats[r].size() == 1 && stats[r][0].empty())) source.stats_rows.push_back(std::move(stats[r]));
    }
  }
  if (!fs::exists(folder / "sweep.csv"))
    unreadable(folder, "the sweep has no sweep.csv (it did not finish; `swarmbox sweep --resume` completes it)");
  std::vector<std::vector<std::string>> table = table_of(folder / "sweep.csv", "the sweep's table");
  if (table.empty()) unreadable(folder, "its sweep.csv is empty");
  source.table_header = table.front();
  const auto column = [&](const char* name) {
    const auto at = std::find(source.table_header.begin(), source.table_header.end(), name);
    return at == source.table_header.end() ? std::string::npos
                                           : static_cast<std::size_t>(at - source.table_header.begin());
  };
  const std::size_t label = column("label"), run_folder = column("folder");
  if (run_folder == std::string::npos) unreadable(folder, "sweep.csv has no folder column");
  for (std::size_t r = 1; r < table.size(); ++r) {
    std::vector<std::string>& row = table[r];
    if (row.size() == 1 && row[0].empty()) continue;
    if (row.size() != source.table_header.size())
      unreadable(folder, "a row of sweep.csv has " + std::to_string(row.size()) + " fields, its header " +
                             std::to_string(source.table_header.size()));
    const fs::path run = folder / row[run_folder];
    const std::size_t error = column("error");
    // a run that failed keeps its row (its error said why) but has no folder to read
    // a sweep run with --summary-only keeps no run folders: its rows are all there is
    if ((error == std::string::npos || row[error].empty()) && !row[run_folder].empty() && fs::is_directory(run)) {
      check_figures_whole(run);
      source.runs.push_back({label == std::string::npos ? row[run_folder] : row[label], read_run_header(run), figures_in(run)});
    }
    source.table_rows.push_back(std::move(row));
  }
  return source;
}

}  // namespace swarmbox
