#pragma once
// A report's appendix: each run's summary.json laid out as labelled tables — the run, its robots,
// collisions, the network's matrices and eigenvalues λ₁ … λ_N, the predictions beside what was
// measured, the checks — never the file's keys as prose.
#include <string>

#include "swarmbox/report/report_sources.hpp"

namespace swarmbox {

/// The tables of one run's summary.
std::string run_appendix_html(const Json& summary);

/// A sweep's: each run's verdicts, and for a consensus sweep every run's eigenvalues in one table.
std::string sweep_appendix_html(const ReportSource& sweep);

/// An inline <math> of a LaTeX-subset symbol ("\lambda_2"); "" stays "".
std::string symbol_html(const std::string& tex);

}  // namespace swarmbox
