#pragma once
// What every figure shares: the margins, the font, the subtitle naming the run, and panels stacked
// over one time axis.
#include <string>
#include <utility>
#include <vector>

#include "swarmbox/render/draw_list.hpp"
#include "swarmbox/render/font.hpp"
#include "swarmbox/render/plot.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

// figure margins [px]: room for the title above, tick labels and axis titles around
inline constexpr double kLeft = 95, kRight = 40, kTop = 84, kBottom = 75;

const Font& font();

/// Layout widths from this one up have room for numbers in legends (a screen's, not a column's) [px].
inline constexpr int kRoomyWidth = 800;

/// "name · N robots · T s · dt s · physics", then on a second line describe_parameters().
std::string describe_run(const World& world);

/// The controller and every parameter of it (defaults filled in), the network, and every --set:
/// "flocking: α 1 · β 0.5 · … · network radius ρ 4.5 m · --set controller.gamma=2".
std::string describe_parameters(const World& world);

/// The robots a figure draws: all, or an even subsample of `limit`.
std::vector<std::size_t> shown_robots(std::size_t n, std::size_t limit);

/// A robot's path through the record's samples.
std::vector<Vec2> path(const Record& r, std::size_t robot);

/// Panels stacked top to bottom, sharing the x axis, their backgrounds drawn; `right` pixels right
/// of them (more than kRight leaves room for a legend outside: legend_room). Three or more that
/// would be too short reflow into columns, left to right then down, while the columns stay wide
/// enough (bottom_of_column says which show the x axis).
std::vector<Axes> stacked_panels(DrawList& list, int width, int height, Range x, const std::vector<Range>& ys,
                                 double right = kRight);

/// A figure `build(right)` draws with its plot `right` px short of the figure's right edge: first
/// with kRight, its legend in a free corner; where none was free (DrawList::legend_room_wanted),
/// again with that room, the legend beside the plot (Axes::draw_legend_outside) — while the plot
/// keeps at least 30% of the width.
template <class Build>
auto with_legend_beside(int width, Build build) {
  auto figure = build(kRight);
  const double room = figure.list.legend_room_wanted();
  if (room > kRight && width - room - kLeft > 0.3 * width) return build(room);
  return figure;
}

/// Whether no panel lies below panel k: it shows the shared x axis's ticks and title.
bool bottom_of_column(const std::vector<Axes>& panels, std::size_t k);

/// The rightmost panel of panel k's row: a legend outside goes beside it.
const Axes& row_end(const std::vector<Axes>& panels, std::size_t k);

/// Two of them.
std::pair<Axes, Axes> stacked_axes(DrawList& list, int width, int height, Range x, Range top, Range bottom,
                                   double right = kRight);

}  // namespace swarmbox
