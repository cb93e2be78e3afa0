// The sweep's summary figure: each variant's outcome against the swept value — on a numeric axis
// joined by lines, or on a categorical axis (the values' labels) as stems without joining lines.
// A value that does not exist ("never" reached, "n/a") is marked as such at the panel's top.
#include <cmath>
#include <optional>
#include <sstream>

#include "figure_layout.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/render/glyphs.hpp"

namespace swarmbox {
namespace {

struct Point {
  double x;
  std::optional<double> y;
  const char* missing = "";  // what to write where y is absent: "never", "n/a"
};

struct Series {
  std::string name;
  Color color;
  std::vector<Point> points;
  bool prediction = false;  // a wide faint line, no markers
};

Range y_range(const std::vector<Series>& panel) {
  Range r;
  r.include(0.0);
  for (const Series& s : panel)
    for (const Point& p : s.points)
      if (p.y) r.include(*p.y);
  Range padded = r.padded(0.08);
  padded.hi += 0.12 * (padded.hi - padded.lo);  // room for the "never" marks along the top
  return padded;
}

void draw_panel(DrawList& list, const Axes& axes, const std::vector<Series>& panel, bool categorical) {
  const double top = axes.y_range().hi - 0.05 * (axes.y_range().hi - axes.y_range().lo);
  for (std::size_t k = 0; k < panel.size(); ++k) {
    const Series& s = panel[k];
    std::vector<Vec2> present;
    for (const Point& p : s.points)
      if (p.y) present.push_back({p.x, *p.y});
    if (s.prediction) {
      if (categorical)
        for (Vec2 p : present) {  // a short bar at each category
          axes.draw_line(list, {{p.x - 0.25, p.y}, {p.x + 0.25, p.y}}, 4.0, s.color);
        }
      else
        axes.draw_line(list, present, 4.0, s.color);
      continue;
    }
    // several measured series side by side at one category: spread them a little
    const double offset =
        categorical ? 0.12 * (static_cast<double>(k) - 0.5 * static_cast<double>(panel.size() - 1)) : 0;
    if (!categorical) axes.draw_line(list, present, 2.0, s.color);
    for (const Point& p : s.points) {
      if (p.y) {
        const Vec2 at = axes.to_pixel({p.x + offset, *p.y});
        if (categorical) list.line(axes.to_pixel({p.x + offset, std::max(axes.y_range().lo, 0.0)}), at, 2.0, s.color);
        list.disc(at, 4.5, s.color);
      } else {
        const Vec2 at = axes.to_pixel({p.x + offset, top});
        list.circle(at, 4.5, 1.8, s.color);
        font().draw(list, p.missing, at + Vec2{7, 0}, 12, s.color, Align::left, VAlign::middle);
      }
    }
  }
}

std::vector<LegendEntry> legend_of(const std::vector<Series>& panel) {
  std::vector<LegendEntry> entries;
  for (const Series& s : panel)
    entries.push_back({s.name, s.color, s.prediction ? LegendEntry::line : LegendEntry::disc});
  return entries;
}

// The panel's data, with points along the lines between them (a legend must not hide either).
std::vector<Vec2> data_points(const std::vector<Series>& panel) {
  std::vector<Vec2> points;
  for (const Series& s : panel)
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      if (!s.points[i].y) continue;
      const Vec2 p{s.points[i].x, *s.points[i].y};
      points.push_back(p);
      if (i + 1 < s.points.size() && s.points[i + 1].y)
        for (int t = 1; t < 16; ++t)
          points.push_back(p + (t / 16.0) * (Vec2{s.points[i + 1].x, *s.points[i + 1].y} - p));
    }
  return points;
}

struct PanelSpec {
  std::vector<Series> series;
  std::string y_title;
};

Figure panels_figure(const Sweep& sweep, int width, int height, const std::vector<PanelSpec>& panels,
                     const std::string& title) {
  Figure fig{"sweep.png", {}};
  DrawList& list = fig.list;
  Range x;
  for (const SweepRow& row : sweep.rows) x.include(row.x);
  x = sweep.numeric ? x.padded(0.04) : Range{x.lo - 0.6, x.hi + 0.6};
  std::vector<Range> ys;
  for (const PanelSpec& p : panels) ys.push_back(y_range(p.series));
  std::vector<Axes> axes = stacked_panels(list, width, height, x, ys);
  std::vector<std::string> names;
  for (const SweepRow& row : sweep.rows) names.push_back(row.label);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    if (!sweep.numeric) axes[k].set_x_categories(names);
    draw_panel(list, axes[k], panels[k].series, !sweep.numeric);
    const bool last = k + 1 == panels.size();
    axes[k].draw_frame(list, font(), last ? sweep.spec.key : "", panels[k].y_title, last);
    if (panels[k].series.size() > 1)
      axes[k].draw_legend_clear_of(list, font(), legend_of(panels[k].series), data_points(panels[k].series));
  }
  std::ostringstream subtitle;
  subtitle << sweep.rows.size() << " runs of " << (sweep.rows.empty() ? std::string() : sweep.rows[0].world.name)
           << (sweep.numeric ? "" : " · categorical values");
  draw_title(list, font(), width, title, subtitle.str());
  return fig;
}

std::optional<double> finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

Figure consensus_sweep(const Sweep& sweep, int width, int height) {
  Series measured{"measured", robot_color(0), {}},
      discrete{"predicted, discrete", with_alpha(colors::goal, 0.5), {}, true},
      continuous{"predicted, k·λ₂", with_alpha(colors::axis, 0.35), {}, true},
      time{"time to consensus", robot_color(2), {}};
  for (const SweepRow& row : sweep.rows) {
    const ConsensusOutcome& c = *row.result.consensus;
    const bool trivial = c.nothing_to_agree_on();
    if (trivial || !c.rate_comparable())
      measured.points.push_back({row.x, std::nullopt, trivial ? "n/a" : "blocked by contact"});
    else
      measured.points.push_back({row.x, c.measured_rate, "no fit"});
    discrete.points.push_back({row.x, finite(c.predicted.rate_discrete)});
    continuous.points.push_back({row.x, finite(c.predicted.rate_continuous)});
    time.points.push_back({row.x, trivial ? std::nullopt : c.time_to_consensus, trivial ? "n/a" : "never"});
  }
  return panels_figure(sweep, width, height,
                       {{{continuous, discrete, measured}, "decay rate [1/s]"}, {{time}, "time to consensus [s]"}},
                       "Convergence against " + sweep.spec.key);
}

Figure flocking_sweep(const Sweep& sweep, int width, int height) {
  // the whole run's minimum is often the starting closest pair; the last quarter shows the spacing
  // the law settles to
  Series separation{"whole run", robot_color(0), {}}, quarter{"last quarter", robot_color(3), {}},
      final{"at the end", robot_color(4), {}}, cohesion{"cohesion radius", robot_color(1), {}},
      pieces{"components at the end", robot_color(2), {}};
  for (const SweepRow& row : sweep.rows) {
    const FlockingOutcome& f = *row.result.flocking;
    separation.points.push_back({row.x, finite(f.min_separation), "n/a"});
    quarter.points.push_back({row.x, finite(f.min_separation_last_quarter), "n/a"});
    final.points.push_back({row.x, finite(f.min_separation_final), "n/a"});
    cohesion.points.push_back({row.x, finite(f.cohesion_radius), "n/a"});
    pieces.points.push_back({row.x, static_cast<double>(f.final_components)});
  }
  // each on its own axis: a spacing of centimetres and a radius of metres do not share one
  return panels_figure(sweep, width, height,
                       {{{separation, quarter, final}, "min separation [m]"},
                        {{cohesion}, "cohesion radius [m]"},
                        {{pieces}, "components at the end"}},
                       "Flock against " + sweep.spec.key);
}

Figure navigation_sweep(const Sweep& sweep, int width, int height) {
  Series distance{"final distance to the goal", robot_color(0), {}}, time{"time to reach the goal", robot_color(2), {}};
  for (const SweepRow& row : sweep.rows) {
    if (!row.result.navigation) continue;
    distance.points.push_back({row.x, row.result.navigation->max_final_distance()});
    time.points.push_back({row.x, row.result.navigation->time_all_reached(), "never"});
  }
  return panels_figure(sweep, width, height,
                       {{{distance}, "final distance to the goal [m]"}, {{time}, "time all reached [s]"}},
                       "Outcome against " + sweep.spec.key);
}

}  // namespace

Figure sweep_figure(const Sweep& sweep, int width, int height) {
  if (!sweep.rows.empty() && sweep.rows[0].result.consensus) return consensus_sweep(sweep, width, height);
  if (!sweep.rows.empty() && sweep.rows[0].result.flocking) return flocking_sweep(sweep, width, height);
  return navigation_sweep(sweep, width, height);
}

}  // namespace swarmbox
