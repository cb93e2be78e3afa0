#pragma once
// report.yaml: the heading of `swarmbox report`'s document, kept beside the runs it reports.
#include <filesystem>

#include "swarmbox/world.hpp"

namespace swarmbox {

/// Reads a report.yaml (title, authors, course, date, notes, lab). Throws WorldError naming the
/// file, line, column and key of any mistake.
ReportSpec load_report_file(const std::filesystem::path& file);

}  // namespace swarmbox
