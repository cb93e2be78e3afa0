// The flocking figures: fragmentation and separation (components.png) and, for Olfati-Saber's
// law, how close the flock is to an α-lattice (lattice.png).
#include <cmath>
#include <sstream>

#include "figure_layout.hpp"
#include "swarmbox/render/color.hpp"
#include "swarmbox/render/figures.hpp"

namespace swarmbox {

Figure components_figure(const World& world, const FlockingOutcome& o, int width, int height) {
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
  const Range t{o.times.front(), std::max(o.times.back(), o.times.front() + 1e-9)};
  const auto [upper, lower] = stacked_axes(list, width, height, t, {c.lo, c.hi + 1}, s.padded(0.06));
  upper.draw_line(list, pieces, 2.2, robot_color(0));
  lower.draw_line(list, separation, 2.2, robot_color(1));
  upper.draw_frame(list, font(), "", "components of the network", false);
  lower.draw_frame(list, font(), "time t [s]", "min separation [m]");
  std::ostringstream note;
  note << describe_run(world);
  if (world.network && world.network->type == NetworkSpec::Type::radius)
    note << " · ρ = " << world.network->rho << " m";
  draw_title(list, font(), width, "Fragmentation and separation", note.str());
  return fig;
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
    panels[p].draw_frame(list, font(), p + 1 == panels.size() ? "time t [s]" : "", titles[p], p + 1 == panels.size());
  }
  std::ostringstream note;
  note << describe_run(world) << " · d = " << l.d << " m, r = " << l.r << " m";
  draw_title(list, font(), width,
             "Towards an α-lattice: deviation energy, connectivity, velocity mismatch, obstacle contacts", note.str());
  return fig;
}

}  // namespace swarmbox
