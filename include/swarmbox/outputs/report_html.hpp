#pragma once
// report.html: one page a student can open from a run or sweep folder (or a CI artifact) and
// print — the world, the verdicts, the summary as tables, every figure, the video. Self-contained:
// an inline stylesheet, relative links only, no script.
#include <string>
#include <vector>

#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// A run folder's page. `summary` is the run's summary.json; `written` names the files the page
/// shows and links (only their names are used: the page sits beside them).
std::string run_report_html(const World& world, const RunResult& result, const Json& summary,
                            const OutputsWritten& written);

/// One variant of a sweep, linked to its own folder's report.html.
struct SweepRunLink {
  std::string label;    ///< the swept value (or its label), e.g. "star"
  std::string folder;   ///< relative to the sweep folder, e.g. "2_star"
  std::string verdict;  ///< one line on how the variant ended
};

/// What a sweep folder's page shows; every path is relative to the sweep folder.
struct SweepReport {
  std::string title;     ///< e.g. the world's name
  std::string subtitle;  ///< e.g. "sweep of network.named over 4 values"
  std::string world_yaml;
  std::vector<std::string> header;             ///< the sweep table's columns
  std::vector<std::vector<std::string>> rows;  ///< its rows, as printed
  std::string table_note;                      ///< what a cell holds (study_table_note)
  std::vector<std::string> figures;            ///< e.g. sweep.png, compare_trajectories.png
  std::vector<SweepRunLink> runs;
};

/// A sweep folder's page: the table, the figures, the world, and a link to every run's page.
std::string sweep_report_html(const SweepReport& report);

}  // namespace swarmbox
