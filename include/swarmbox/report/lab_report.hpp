#pragma once
// `swarmbox report`: one document for one or several runs and sweeps, as a lab report is — a title
// block (report.yaml or a world's `report:`), then for each folder its law as an equation, its
// parameters with symbols and units, its verdicts, its figures numbered and captioned, the
// students' notes placed after the figures they name, and the summaries as labelled tables in an
// appendix. The page is self-contained (figures inlined, no script), laid out for A4 print.
#include <filesystem>
#include <string>
#include <vector>

#include "swarmbox/report/report_sources.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

class PrintFigures;

/// The page's generator tag: what marks a file as a report swarmbox wrote (and may replace).
inline constexpr char kReportGenerator[] = "<meta name=\"generator\" content=\"swarmbox report\">";

struct LabReportInput {
  std::vector<ReportSource> sources;
  ReportSpec spec;                   ///< title, authors, course, date (any may be empty)
  std::string notes;                 ///< the notes' Markdown; empty: none
  std::filesystem::path notes_file;  ///< where it was read (images resolve from its folder)
  std::string date;                  ///< the footer's date (spec.date when given)
  /// Draws the figures again for the size they print (vector); null: the runs' PNGs as they are
  PrintFigures* print_figures = nullptr;
};

struct LabReport {
  std::string html;
  std::size_t figure_count = 0;
  /// The smallest share of its own size a figure prints at (its PNG's inches against the half page
  /// it gets): a 1280 px figure at 100 dpi prints at 0.26, its text a quarter of its size in points.
  double smallest_print_scale = 1.0;  ///< over the figures printed as their PNGs
  /// "Figure 3 (a2a5/field.png) is the run's PNG: why": those print_figures could not draw again
  std::vector<std::string> raster_figures;
};

/// The whole page. Throws std::invalid_argument naming the notes' file, line and column when an
/// image of the notes names no figure of the report, or names several.
LabReport lab_report(const LabReportInput& input);

/// The lab's name for the file: BE_<lab>_<LAST1>_<LAST2>.<extension> when the spec has authors
/// (<lab> from spec.lab, else from the first folder's law: Navigation, Consensus, Flocking),
/// else report.<extension>.
std::string report_file_name(const ReportSpec& spec, const std::vector<ReportSource>& sources,
                             const std::string& extension);

}  // namespace swarmbox
