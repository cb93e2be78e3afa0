// The flocking figures: fragmentation and separation (components.png) and, for Olfati-Saber's
// law, how close the flock is to an α-lattice (lattice.png).
#include <cmath>
#include <iomanip>
#include <sstream>

#include "figure_layout.hpp"
#include "swarmbox/render/color.hpp"
#include "swarmbox/render/figures.hpp"

namespace swarmbox {

// drawn with the plot `right` px short of the right edge (with_legend_beside)
static Figure components_figure(const World& world, const FlockingOutcome& o, int width, int height, double right) {
  Figure fig{"components.png", {}};
  DrawList& list = fig.list;
  std::vector<Vec2> pieces, separation;
  Range c, s;
  for (std::size_t k = 0; k < o.times.size(); ++k) {
    pieces.push_back({o.times[k], o.components[k]});
    c.include(o.components[k]);
    if (std::isfinite(o.separation[k])) separation.push_back({o.times[k], o.separation[k]}), s.include(o.separation[k]);
  }
  c.include(0.0);
  s.include(0.0);
  if (o.contact_distance > 0.0) s.include(o.contact_distance);
  const Range t{o.times.front(), std::max(o.times.back(), o.times.front() + 1e-9)};
  // the separation has its own panel and scale: nothing of another size (a cohesion radius) beside it
  const auto [upper, lower] = stacked_axes(list, width, height, t, {c.lo, c.hi + 1}, s.padded(0.06), right);
  upper.draw_line(list, pieces, 2.2, robot_color(0));
  std::vector<LegendEntry> legend;
  // the numbers where the figure has room for them (summary.json has them all)
  const bool numbers = width >= kRoomyWidth;
  std::ostringstream closest;
  closest << std::setprecision(3) << "closest pair";
  if (numbers) closest << ": min " << o.min_separation << " m, end " << o.min_separation_final << " m";
  legend.push_back({closest.str(), robot_color(1)});
  if (o.contact_distance > 0.0) {
    // where the bodies touch: a flock resting on this line is packed by contact, not spaced by the law
    lower.draw_line(list, {{t.lo, o.contact_distance}, {t.hi, o.contact_distance}}, 1.2, colors::collision);
    std::ostringstream touch;
    touch << std::setprecision(3) << "bodies touch";
    if (numbers) touch << " (2r = " << o.contact_distance << " m)";
    touch << (o.packed_since ? ": packed by contact" : "");
    legend.push_back({touch.str(), colors::collision});
  }
  lower.draw_line(list, separation, 2.2, robot_color(1));
  if (std::isfinite(o.min_separation_last_quarter)) {
    const double from = t.lo + 0.75 * (t.hi - t.lo);
    lower.draw_line(list, {{from, o.min_separation_last_quarter}, {t.hi, o.min_separation_last_quarter}}, 3.0,
                    robot_color(2));
    std::ostringstream quarter;
    quarter << std::setprecision(3) << "last quarter's min";
    if (numbers) quarter << " " << o.min_separation_last_quarter << " m";
    legend.push_back({quarter.str(), robot_color(2)});
  }
  upper.draw_frame(list, font(), "", "components", false);
  lower.draw_frame(list, font(), "time t [s]", "separation [m]");
  // the legend in the corner its lines leave free (the horizontal ones sampled along their length)
  std::vector<Vec2> drawn = separation;
  const auto along = [&](double from, double y) {
    for (int k = 0; k <= 40; ++k) drawn.push_back({from + (t.hi - from) * k / 40.0, y});
  };
  if (o.contact_distance > 0.0) along(t.lo, o.contact_distance);
  if (std::isfinite(o.min_separation_last_quarter)) along(t.lo + 0.75 * (t.hi - t.lo), o.min_separation_last_quarter);
  if (right > kRight)
    upper.draw_legend_outside(list, font(), legend);  // beside both panels: room for its rows
  else
    lower.draw_legend_clear_of(list, font(), legend, drawn);
  std::ostringstream note;
  note << describe_run(world);  // the network's radius among the rest
  // what the upper panel shows, in words: the outcome, not the setting
  if (o.final_components > 1) {
    note << "\nfragmented: " << o.final_components << " groups at the end";
    if (o.initial_components > 1)
      note << ", " << o.initial_components << " at the start";
    else if (o.fragmented_at)
      note << ", apart from t = " << *o.fragmented_at << " s";
  } else if (o.max_components > 1) {
    note << "\nin up to " << o.max_components << " pieces, whole again at the end";
  } else {
    note << "\nconnected throughout";
  }
  draw_title(list, font(), width, "Fragmentation and separation", note.str());
  return fig;
}

Figure components_figure(const World& world, const FlockingOutcome& o, int width, int height) {
  return with_legend_beside(width, [&](double right) { return components_figure(world, o, width, height, right); });
}

Figure lattice_figure(const World& world, const LatticeOutcome& l, int width, int height) {
  Figure fig{"lattice.png", {}};
  DrawList& list = fig.list;
  // deviation energy, relative connectivity, velocity mismatch, robot–obstacle contacts over time
  const std::vector<const std::vector<double>*> rows = {&l.deviation_energy, &l.connectivity, &l.velocity_mismatch,
                                                        &l.obstacle_contacts};
  // E(q): deviation energy; rank L/(N − 1): relative connectivity; K(v): velocity mismatch
  const std::vector<const char*> titles = {"E(q) [m²]", "rank L/(N−1)", "K(v) [m²/s²]", "contacts"};
  std::vector<Range> ranges;
  std::vector<std::vector<Vec2>> lines(rows.size());
  for (std::size_t p = 0; p < rows.size(); ++p) {
    Range r;
    r.include(0.0);
    for (std::size_t k = 0; k < l.times.size(); ++k) {
      lines[p].push_back({l.times[k], (*rows[p])[k]});
      r.include((*rows[p])[k]);
    }
    if (p == 1) r.include(1.0);
    if (r.hi - r.lo < 1e-12) r.hi = r.lo + 1.0;
    ranges.push_back(r.padded(0.06));
  }
  const Range t{l.times.front(), std::max(l.times.back(), l.times.front() + 1e-9)};
  const std::vector<Axes> panels = stacked_panels(list, width, height, t, ranges);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    panels[p].draw_line(list, lines[p], 2.2, robot_color(p));
    panels[p].draw_frame(list, font(), bottom_of_column(panels, p) ? "time t [s]" : "", titles[p], bottom_of_column(panels, p));
  }
  std::ostringstream note;
  note << describe_run(world) << "\nd = " << l.d << " m, r = " << l.r << " m";
  draw_title(list, font(), width,
             "Towards an α-lattice: deviation energy, connectivity, velocity mismatch, obstacle contacts", note.str());
  return fig;
}

}  // namespace swarmbox
