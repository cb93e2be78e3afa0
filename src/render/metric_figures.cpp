// metrics.png: the user's own metrics over time, a panel each (they have scales of their own).
#include <sstream>

#include "figure_layout.hpp"
#include "swarmbox/render/color.hpp"
#include "swarmbox/render/figures.hpp"

namespace swarmbox {

// Beyond this many metrics the panels get too thin to read: the first ones are drawn, the rest named.
constexpr std::size_t kMaxMetricPanels = 6;

Figure metrics_figure(const World& world, const std::vector<MetricSeries>& metrics, int width, int height) {
  Figure fig{"metrics.png", {}};
  DrawList& list = fig.list;
  const std::size_t shown = std::min(metrics.size(), kMaxMetricPanels);
  Range t;
  std::vector<Range> ranges;
  std::vector<std::vector<Vec2>> lines(shown);
  for (std::size_t p = 0; p < shown; ++p) {
    const MetricSeries& m = metrics[p];
    Range r;
    for (std::size_t k = 0; k < m.times.size(); ++k) {
      lines[p].push_back({m.times[k], m.values[k]});
      r.include(m.values[k]);
      t.include(m.times[k]);
    }
    if (m.times.empty()) r.include(0.0);
    if (r.hi - r.lo < 1e-12 * std::max(1.0, std::abs(r.hi))) r = {r.lo - 0.5, r.hi + 0.5};  // a constant
    ranges.push_back(r.padded(0.06));
  }
  if (t.hi <= t.lo) t = {t.lo, t.lo + 1e-9};
  const std::vector<Axes> panels = stacked_panels(list, width, height, t, ranges);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    panels[p].draw_line(list, lines[p], 2.2, robot_color(p));
    const bool last = bottom_of_column(panels, p);
    panels[p].draw_frame(list, font(), last ? "time t [s]" : "", metrics[p].name, last);
  }
  std::ostringstream note;
  note << describe_run(world);
  if (metrics.size() > shown) note << "\n" << metrics.size() - shown << " more in metrics.csv";
  draw_title(list, font(), width, "Metrics over time", note.str());
  return fig;
}

}  // namespace swarmbox
