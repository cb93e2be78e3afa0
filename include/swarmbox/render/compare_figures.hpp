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

/// compare_trajectories.png, compare_positions.png, compare_velocities.png and, for consensus and
/// flocking, compare_disagreement.png. `labels` names the runs (one each). Throws
/// std::invalid_argument for runs of different kinds, naming them.
std::vector<Figure> compare_figures(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels,
                                    int width, int height, const std::string& subtitle = "");

}  // namespace swarmbox
