#pragma once
// Runs drawn together (`swarmbox compare`, and every sweep): trajectories overlaid (or side by
// side when the runs do not share robots), positions and velocities over time as small multiples
// with shared axes, and for consensus and flocking the disagreement of every run on one log axis.
#include <string>
#include <vector>

#include "swarmbox/render/figures.hpp"
#include "swarmbox/study/run_folder.hpp"

namespace swarmbox {

/// What kind of run a world is, for comparing: its controller's type ("consensus", ...).
std::string run_kind(const World& world);

/// The analysis a run on disk carries ("consensus", "flocking"; "" for none): what its summary.json
/// and metrics.csv measured, whichever law drove it.
std::string analysis_of(const RunOnDisk& run);

/// The analysis every run carries ("consensus", "flocking"), or "" when they share none.
std::string shared_analysis(const std::vector<RunOnDisk>& runs);

/// The user's metrics every run measured (summary.json's metrics and a metrics.csv column), in the
/// first run's order: compare_metrics.png draws each.
std::vector<std::string> shared_metrics(const std::vector<RunOnDisk>& runs);

/// What drove a run on disk: its summary's controller (a law's name, "python: f", ...).
std::string driver_of(const RunOnDisk& run);

/// The runs' common kind, or "mixed" when their laws differ.
std::string comparison_kind(const std::vector<RunOnDisk>& runs);

/// compare_trajectories.png, compare_positions.png, compare_velocities.png and, when every run
/// carries the consensus or the flocking analysis, compare_disagreement.png. Runs of different laws
/// compare (mine against the built-in, Python against C++): what they share is drawn. `labels`
/// names the runs (one each).
std::vector<Figure> compare_figures(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels,
                                    int width, int height, const std::string& subtitle = "");

}  // namespace swarmbox
