#pragma once
// The lab report's figures, from a run's Record: trajectories, positions and velocities over time,
// and (for potential fields) the field itself. Each is built as a DrawList, so its geometry can be
// tested without OpenGL, then rendered and written as PNG.
#include <filesystem>
#include <string>
#include <vector>

#include "swarmbox/cancel.hpp"
#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/plot.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

class Study;
struct GridPointStats;

struct Figure {
  std::string file;  ///< e.g. "trajectories.png"
  VectorDrawList list;  ///< keeps its vector items too, for write_figures' SVG
  int height = 0;  ///< pixels, when taller than the figures' usual size (small multiples); 0: the usual
};

/// The region of the plane a world's pictures show: every recorded position, every obstacle, the
/// goal, with a margin — or the world's own `view`.
Range2 world_extent(const World& world, const Record& record);

/// `result` may be null; with a consensus outcome the predicted meeting points are marked.
Figure trajectories_figure(const World& world, const Record& record, int width, int height,
                           const RunResult* result = nullptr);
Figure positions_figure(const World& world, const Record& record, int width, int height);
/// Unicycles: the signed forward velocity and the heading, wrapped to (−π, π] unless `unwrap_angles`,
/// and held while a robot rests (said on its axis) unless its law steers to headings (go_to_pose,
/// render/headings.hpp); integrators: the velocity components.
Figure velocities_figure(const World& world, const Record& record, int width, int height, bool unwrap_angles = false);
/// Potential-field worlds only: U as a colour map with contours, arrows of −∇U, and the paths.
Figure field_figure(const World& world, const PotentialFieldSpec& spec, const Record& record, int width, int height);

/// Consensus runs: the disagreement over time on a log axis, the fitted decay and the predicted one.
Figure disagreement_figure(const World& world, const ConsensusOutcome& outcome, int width, int height);

/// Flocking on a radius network: the number of connected components and the minimum separation
/// over time (fragmentation, and how close robots came).
Figure components_figure(const World& world, const FlockingOutcome& outcome, int width, int height);

/// The user's own metrics (the world's metrics: list, the controller's), a panel each over time.
Figure metrics_figure(const World& world, const std::vector<MetricSeries>& metrics, int width, int height);

/// Olfati-Saber's law: deviation energy, relative connectivity, velocity mismatch and robot–obstacle
/// contacts over time.
Figure lattice_figure(const World& world, const LatticeOutcome& lattice, int width, int height);

/// A study (study_outputs.hpp): sweep.png, each outcome against the first key (one line per value of
/// the others, the 95% interval across seeds as a band); and sweep_heatmap.png when the study has
/// two numeric keys.
std::vector<Figure> study_figures(const Study& study, const std::vector<GridPointStats>& stats, int width, int height);

/// Every figure that applies to the world and its run.
std::vector<Figure> all_figures(const World& world, const Record& record, const RunResult& result, int width,
                                int height, bool unwrap_angles = false);

/// Renders and writes each figure into the folder; with `svg`, also as NAME.svg beside NAME.png
/// (svg.hpp), drawn from the same list at the canvas's size. The PNGs state `dpi`. Figures made
/// under a FigureScale (draw_list.hpp) are laid out at the canvas's size over that scale. Returns
/// the paths written. With `pdf`, also NAME.pdf (pdf_figure.hpp), the figure's inches at `dpi`. Stops with RunCancelled between figures when `cancel` is raised.
std::vector<std::filesystem::path> write_figures(const std::vector<Figure>& figures,
                                                 const std::filesystem::path& folder, Canvas& canvas,
                                                 CancelFlag cancel = {}, bool svg = false, double dpi = 100.0,
                                                 bool pdf = false);

}  // namespace swarmbox
