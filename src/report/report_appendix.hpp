#pragma once
// A report's appendix: each run's summary.json laid out as labelled tables — the run, its robots,
// collisions, the network's matrices and eigenvalues λ₁ … λ_N, the predictions beside what was
// measured, the checks — never the file's keys as prose.
#include <string>
#include <utility>
#include <vector>

#include "swarmbox/report/report_sources.hpp"

namespace swarmbox {

/// One row per run (its name and summary): N, Δt, T, contacts, clearance and, for consensus,
/// λ₂ and the rates beside each other.
std::string runs_glance_html(const std::vector<std::pair<std::string, const Json*>>& runs);

/// The tables of one run's summary the glance leaves out: robots, network, the prediction.
std::string run_appendix_html(const Json& summary);

/// A sweep's: for a consensus sweep, every run's eigenvalues in one table.
std::string sweep_appendix_html(const ReportSource& sweep);

/// An inline <math> of a LaTeX-subset symbol ("\lambda_2"); "" stays "".
std::string symbol_html(const std::string& tex);

}  // namespace swarmbox
