// A study's figures, drawn from its grid points' statistics. sweep.png: each outcome against the
// first key — on a numeric axis joined by lines, or on a categorical axis as stems — with one line
// per value of the other keys, and the 95% interval across seeds as a band (an error bar on a
// categorical axis). A value that does not exist ("never" reached, "n/a") is marked as such at the
// panel's top. sweep_heatmap.png: for two numeric keys, the headline outcomes over the grid.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

#include "figure_layout.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/render/glyphs.hpp"
#include "swarmbox/study/study_outputs.hpp"

namespace swarmbox {
namespace {

struct Point {
  double x;
  std::optional<double> y, low, high;
  std::string missing;  // what to write where y is absent: "never", "n/a"
  std::string of;       // where y is over fewer runs than the point ran: "n = 3/6"
};

struct Series {
  std::string name;
  Color color;
  std::vector<Point> points;
  bool prediction = false;  // a dashed line over the measurements, no markers
};

Range y_range(const std::vector<Series>& panel) {
  Range r;
  r.include(0.0);
  for (const Series& s : panel)
    for (const Point& p : s.points) {
      if (p.y) r.include(*p.y);
      if (p.low && std::isfinite(*p.low)) r.include(*p.low);
      if (p.high && std::isfinite(*p.high)) r.include(*p.high);
    }
  Range padded = r.padded(0.08);
  padded.hi += 0.12 * (padded.hi - padded.lo);  // room for the "never" marks along the top
  return padded;
}

double clamp_y(const Axes& axes, double y) {
  return std::clamp(y, axes.y_range().lo, axes.y_range().hi);
}

void draw_panel(DrawList& list, const Axes& axes, const std::vector<Series>& panel, bool categorical) {
  const double top = axes.y_range().hi - 0.05 * (axes.y_range().hi - axes.y_range().lo);
  std::size_t measured = 0;
  for (const Series& s : panel) measured += s.prediction ? 0 : 1;
  std::size_t k = 0;
  std::vector<Box> notes;  // the annotations drawn: a later one that would sit on one is left out
  const auto note = [&](const std::string& text, Vec2 at, float size, Color color, Align align) {
    const double w = font().width(text, size);
    const double x0 = align == Align::right ? at.x - w : at.x;
    const Box b{x0, at.y - 0.5 * size, x0 + w, at.y + 0.5 * size};
    for (const Box& o : notes)
      if (b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1) return;
    notes.push_back(b);
    font().draw(list, text, at, size, color, align, VAlign::middle);
  };
  for (const Series& s : panel) {
    std::vector<Vec2> present;
    for (const Point& p : s.points)
      if (p.y) present.push_back({p.x, *p.y});
    if (s.prediction) continue;  // over the measurements, below
    // several measured series side by side at one category: spread them a little
    const double offset = categorical ? 0.12 * (static_cast<double>(k) - 0.5 * static_cast<double>(measured - 1)) : 0;
    ++k;
    // the interval across seeds: on a numeric axis a band (one shape: no seams) through each run of
    // neighbouring points that have one; error bars on a categorical axis, and on every point of a
    // series with a point no band can reach (every point or none)
    const Color band = with_alpha(s.color, measured > 2 ? 0.12 : 0.22);  // overlapping bands stay apart
    const auto has_interval = [](const Point& p) {
      return p.low && p.high && std::isfinite(*p.low) && std::isfinite(*p.high);
    };
    bool bars = categorical;
    if (!categorical) {
      std::vector<Vec2> lower, upper;
      const auto flush = [&] {
        if (lower.size() >= 2) list.band(lower, upper, band);
        bars |= lower.size() == 1;
        lower.clear();
        upper.clear();
      };
      for (const Point& p : s.points) {
        if (!has_interval(p)) {
          flush();
          continue;
        }
        lower.push_back(axes.to_pixel({p.x, clamp_y(axes, *p.low)}));
        upper.push_back(axes.to_pixel({p.x, clamp_y(axes, *p.high)}));
      }
      flush();
    }
    if (bars)
      for (const Point& p : s.points) {
        if (!has_interval(p)) continue;
        const Vec2 lo = axes.to_pixel({p.x + offset, clamp_y(axes, *p.low)});
        const Vec2 hi = axes.to_pixel({p.x + offset, clamp_y(axes, *p.high)});
        list.line(lo, hi, 1.6, s.color);
        list.line(lo - Vec2{5, 0}, lo + Vec2{5, 0}, 1.6, s.color);
        list.line(hi - Vec2{5, 0}, hi + Vec2{5, 0}, 1.6, s.color);
      }
    if (!categorical) axes.draw_line(list, present, 2.0, s.color);
    for (const Point& p : s.points) {
      if (p.y) {
        const Vec2 at = axes.to_pixel({p.x + offset, *p.y});
        if (categorical) list.line(axes.to_pixel({p.x + offset, std::max(axes.y_range().lo, 0.0)}), at, 2.0, s.color);
        list.disc(at, 4.5, s.color);
        if (!p.of.empty()) {  // right of the point, or left of it at the panel's right edge
          const bool room = axes.to_pixel({axes.x_range().hi, 0}).x - at.x > 60;
          note(p.of, at + Vec2{room ? 7.0 : -7.0, -9}, 13, s.color, room ? Align::left : Align::right);
        }
      } else if (!p.missing.empty()) {
        // near the panel's top, the ring wholly inside it however short the panel
        const Vec2 at{axes.to_pixel({p.x + offset, top}).x,
                      std::max(axes.to_pixel({p.x + offset, top}).y, axes.box().y0 + 6.0)};
        list.circle(at, 4.5, 1.8, s.color);
        note(p.missing, at + Vec2{7, 0}, 13, s.color, Align::left);
      }
    }
  }
  // predictions last, dashed: visible where the measurements agree with them
  for (const Series& s : panel) {
    if (!s.prediction) continue;
    std::vector<Vec2> present;
    for (const Point& p : s.points)
      if (p.y) present.push_back({p.x, *p.y});
    if (categorical)
      for (Vec2 p : present) axes.draw_line(list, {{p.x - 0.25, p.y}, {p.x + 0.25, p.y}}, 2.2, s.color, Stroke::dashed);
    else
      axes.draw_line(list, present, 2.2, s.color, Stroke::dashed);
  }
}

std::vector<LegendEntry> legend_of(const std::vector<Series>& panel) {
  std::vector<LegendEntry> entries;
  for (const Series& s : panel)
    entries.push_back({s.name, s.color, s.prediction ? LegendEntry::dashed : LegendEntry::disc});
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
      for (const auto& bound : {s.points[i].low, s.points[i].high})
        if (bound && std::isfinite(*bound)) points.push_back({p.x, *bound});
      if (i + 1 < s.points.size() && s.points[i + 1].y)
        for (int t = 1; t < 16; ++t)
          points.push_back(p + (t / 16.0) * (Vec2{s.points[i + 1].x, *s.points[i + 1].y} - p));
    }
  return points;
}

// One series of a panel: which metric, named how, drawn how.
struct SeriesSpec {
  std::string metric;
  std::string name;
  Color color;
  bool prediction = false;
};

struct PanelSpec {
  std::vector<SeriesSpec> series;
  std::string y_title;
  std::size_t headline = 0;  // the series drawn once per line when the study has several keys
  bool share = false;        // a proportion of runs: its axis is 0 … 1, whatever the data
};

std::vector<PanelSpec> analysis_panels(const Study& study) {
  switch (study.kind()) {
    case StudyKind::consensus:
      return {{{{"rate_continuous", "predicted, k·λ₂", colors::axis, true},
                {"rate_discrete", "predicted, discrete", colors::goal, true},
                {"measured_rate", "measured, where comparable", robot_color(0)}},
               "decay rate [1/s]",
               2},
              {{{"time_to_consensus", "time to consensus", robot_color(2)}}, "time to consensus [s]"}};
    case StudyKind::flocking: {
      // the whole run's minimum is often the starting closest pair; the last quarter shows the
      // spacing the law settles to. Each on its own axis: centimetres and metres do not share one
      std::vector<PanelSpec> panels{
          {{{"min_separation", "whole run", robot_color(0)},
            {"min_separation_last_quarter", "last quarter", robot_color(3)},
            {"min_separation_final", "at the end", robot_color(4)}},
           "min separation [m]",
           1},
          {{{"cohesion_radius", "cohesion radius", robot_color(1)}}, "cohesion radius [m]"},
          {{{"final_components", "components at the end", robot_color(2)}}, "components (end)"}};
      if (study.seeds_per_point() > 1)
        panels.push_back({{{"fragmented", "runs ending fragmented", robot_color(5)}}, "share fragmented", 0, true});
      return panels;
    }
    case StudyKind::navigation:
      return {{{{"final_distance", "final distance to the goal", robot_color(0)}}, "final distance to the goal [m]"},
              {{{"time_reached", "time to reach the goal", robot_color(2)}}, "time all reached [s]"}};
    case StudyKind::other:
      break;
  }
  return {{{{"min_clearance", "min clearance", robot_color(0)}}, "min clearance [m]"},
          {{{"collisions", "collision episodes", robot_color(2)}}, "collision episodes"}};
}

// Whether some grid point's runs did not all reach `metric` (it is blank in some of their rows)
bool some_missed(const Study& study, const std::vector<GridPointStats>& stats, const std::string& metric) {
  for (const GridPointStats& p : stats)
    if (const Spread* s = p.find(study, metric); p.runs > p.failed && (!s || static_cast<std::size_t>(s->n) < p.runs - p.failed))
      return true;
  return false;
}

// the analysis' panels; where some runs never reached its quantity, the share that did (with its
// Wilson interval) beside the mean over those; then one for each of the world's own metrics
std::vector<PanelSpec> panels_of(const Study& study, const std::vector<GridPointStats>& stats) {
  std::vector<PanelSpec> panels = analysis_panels(study);
  if (study.kind() == StudyKind::consensus && some_missed(study, stats, "time_to_consensus"))
    panels.push_back({{{"converged", "runs reaching consensus", robot_color(5)}}, "share converged", 0, true});
  if (study.kind() == StudyKind::navigation && some_missed(study, stats, "time_reached"))
    panels.push_back({{{"reached", "runs reaching the goal", robot_color(5)}}, "share reached", 0, true});
  std::size_t k = 0;
  for (const std::string& name : study.user_metrics()) {
    panels.push_back({{{name + "_final", name + " at the end", robot_color(k)},
                       {name + "_mean", name + ", mean over the run", with_alpha(robot_color(k), 0.45)}},
                      name});
    ++k;
  }
  return panels;
}

// The grid points with the same values of every key but the first: one line each.
std::map<std::vector<std::size_t>, std::vector<const GridPointStats*>> lines_of(
    const std::vector<GridPointStats>& stats) {
  std::map<std::vector<std::size_t>, std::vector<const GridPointStats*>> lines;
  for (const GridPointStats& p : stats) lines[{p.values.begin() + 1, p.values.end()}].push_back(&p);
  return lines;
}

std::string others_label(const Study& study, const std::vector<std::size_t>& others) {
  std::string label;
  for (std::size_t a = 0; a < others.size(); ++a) {
    if (!label.empty()) label += ", ";
    const std::string& key = study.spec().axes[a + 1].key;
    const auto dot = key.find_last_of('.');
    label += (dot == std::string::npos ? key : key.substr(dot + 1)) + " " + study.value_label(a + 1, others[a]);
  }
  return label;
}

Series series_of(const Study& study, const std::vector<const GridPointStats*>& points, const SeriesSpec& spec,
                 std::string name, Color color) {
  Series s{std::move(name), color, {}, spec.prediction};
  for (const GridPointStats* p : points) {
    const Spread* m = p->find(study, spec.metric);
    Point point{study.x(0, p->values[0]), std::nullopt, std::nullopt, std::nullopt, "", ""};
    if (m && m->n > 0) {
      point.y = m->mean;
      // a mean over the runs that reached the quantity says over how many
      if (static_cast<std::size_t>(m->n) < p->runs) point.of = "n = " + std::to_string(m->n) + "/" + std::to_string(p->runs);
      if (m->n > 1) {
        point.low = m->low;
        point.high = m->high;
      }
    } else if (p->runs > 0) {
      point.missing = missing_reason(study, *p, spec.metric);
    }
    s.points.push_back(point);
  }
  return s;
}

Figure lines_figure(const Study& study, const std::vector<GridPointStats>& stats, int width, int height) {
  Figure fig{"sweep.png", {}};
  DrawList& list = fig.list;
  const bool numeric = study.numeric(0);
  const auto lines = lines_of(stats);
  std::vector<std::vector<Series>> panels;
  const std::vector<PanelSpec> specs = panels_of(study, stats);
  for (const PanelSpec& spec : specs) {
    std::vector<Series> panel;
    if (lines.size() == 1) {
      for (const SeriesSpec& s : spec.series)
        panel.push_back(series_of(study, lines.begin()->second, s, s.name, s.color));
    } else {
      std::size_t k = 0;
      for (const auto& [others, points] : lines)
        panel.push_back(
            series_of(study, points, spec.series[spec.headline], others_label(study, others), robot_color(k++)));
    }
    panels.push_back(std::move(panel));
  }
  Range x;
  for (std::size_t v = 0; v < study.spec().axes[0].values.size(); ++v) x.include(study.x(0, v));
  x = numeric ? x.padded(0.04) : Range{x.lo - 0.6, x.hi + 0.6};
  std::vector<Range> ys;
  for (std::size_t k = 0; k < panels.size(); ++k)
    ys.push_back(specs[k].share ? Range{-0.05, 1.12} : y_range(panels[k]));  // room above for "never" marks
  // a panel's legend in a corner clear of its data, else all of them outside, right of the panels
  const auto has_legend = [&](std::size_t k) { return panels[k].size() > 1 && (lines.size() == 1 || k == 0); };
  double right = kRight;
  {
    DrawList scratch;
    const std::vector<Axes> trial = stacked_panels(scratch, width, height, x, ys);
    for (std::size_t k = 0; k < panels.size(); ++k)
      if (has_legend(k) && !trial[k].legend_fits_clear_of(font(), legend_of(panels[k]), data_points(panels[k])))
        right = std::max(right, legend_room(font(), legend_of(panels[k])));
  }
  std::vector<Axes> axes = stacked_panels(list, width, height, x, ys, right);
  std::vector<std::string> names;
  for (std::size_t v = 0; v < study.spec().axes[0].values.size(); ++v) names.push_back(study.value_label(0, v));
  for (std::size_t k = 0; k < panels.size(); ++k) {
    if (!numeric) axes[k].set_x_categories(names);
    draw_panel(list, axes[k], panels[k], !numeric);
    const bool last = bottom_of_column(axes, k);
    axes[k].draw_frame(list, font(), last ? study.spec().axes[0].key : "", specs[k].y_title, last);
    // one legend for lines that are the same in every panel (the other keys' values)
    if (has_legend(k) && right > kRight)
      row_end(axes, k).draw_legend_outside(list, font(), legend_of(panels[k]));
    else if (has_legend(k))
      axes[k].draw_legend_clear_of(list, font(), legend_of(panels[k]), data_points(panels[k]));
  }
  std::ostringstream subtitle;
  subtitle << study.size() << " runs of " << study.base().name;
  if (study.seeds_per_point() > 1) {
    // the n the statistics are over: every seed at every point, or as each short point is marked
    bool short_point = false;
    for (const auto& panel : panels)
      for (const Series& s : panel)
        for (const Point& p : s.points) short_point = short_point || !p.of.empty();
    subtitle << " · " << study.grid_points() << " grid points × " << study.seeds_per_point()
             << " seeds · mean and 95% interval over ";
    if (short_point)
      subtitle << "the runs that reached each quantity (n marked where fewer than " << study.seeds_per_point() << ")";
    else
      subtitle << "n = " << study.seeds_per_point() << " runs at every point";
  }
  if (!numeric) subtitle << " · categorical values";
  std::string title = study.kind() == StudyKind::consensus ? "Convergence"
                      : study.kind() == StudyKind::flocking                               ? "Flock"
                                                                                          : "Outcome";
  draw_title(list, font(), width, title + " against " + study.spec().axes[0].key, subtitle.str());
  return fig;
}

// ---- the heat map ------------------------------------------------------------------------------

struct HeatSpec {
  const char* metric;
  const char* title;
};

std::vector<HeatSpec> heat_metrics(const Study& study) {
  switch (study.kind()) {
    case StudyKind::consensus:
      if (study.seeds_per_point() > 1)
        return {{"time_to_consensus", "time to consensus [s]"},
                {"measured_rate", "measured rate, where comparable [1/s]"},
                {"converged", "share of runs reaching consensus"}};
      return {{"time_to_consensus", "time to consensus [s]"}, {"measured_rate", "measured rate, where comparable [1/s]"}};
    case StudyKind::flocking:
      return {{"final_components", "components at the end"}, {"fragmented", "runs ending fragmented"}};
    case StudyKind::navigation:
      return {{"final_distance", "final distance to the goal [m]"}, {"reached", "runs reaching the goal"}};
    case StudyKind::other:
      break;
  }
  return {{"collisions", "collision episodes"}};
}

std::string cell_text(double v) {
  std::ostringstream s;
  s << std::setprecision(3) << v;
  return s.str();
}

void heat_panel(DrawList& list, const Study& study, const std::vector<GridPointStats>& stats, const HeatSpec& spec,
                Box box) {
  const std::size_t nx = study.spec().axes[0].values.size(), ny = study.spec().axes[1].values.size();
  Range values;
  for (const GridPointStats& p : stats)
    if (const Spread* s = p.find(study, spec.metric); s && s->n > 0) values.include(s->mean);
  if (values.empty()) values = {0.0, 1.0};
  if (values.hi == values.lo) values = {values.lo - 0.5, values.hi + 0.5};
  const double cw = box.width() / static_cast<double>(nx), ch = box.height() / static_cast<double>(ny);
  for (const GridPointStats& p : stats) {
    const double x0 = box.x0 + cw * static_cast<double>(p.values[0]);
    const double y1 = box.y1 - ch * static_cast<double>(p.values[1]);  // the second key grows upwards
    const Spread* s = p.find(study, spec.metric);
    if (s && s->n > 0) {
      const double t = (s->mean - values.lo) / (values.hi - values.lo);
      list.colormap_rectangle({x0, y1 - ch}, {x0 + cw, y1}, t, t, t, t, 0);
      // a mean over fewer seeds than ran (the others never got there) says so
      std::string text = cell_text(s->mean);
      if (s->n < p.runs - p.failed) text += " (" + std::to_string(s->n) + "/" + std::to_string(p.runs - p.failed) + ")";
      if (cw > 44 && ch > 20)
        font().draw(list, text, {x0 + 0.5 * cw, y1 - 0.5 * ch}, 13, t > 0.6 ? colors::text : Color{255, 255, 255, 255},
                    Align::center, VAlign::middle);
    } else {
      list.rectangle({x0, y1 - ch}, {x0 + cw, y1}, Color{225, 225, 225, 255});
      if (p.runs > 0 && cw > 44)
        font().draw(list, missing_reason(study, p, spec.metric), {x0 + 0.5 * cw, y1 - 0.5 * ch}, 12, colors::axis,
                    Align::center, VAlign::middle);
    }
  }
  // the grid's labels: the values themselves, the numbers the user chose — every k-th where cells
  // are narrower than their labels (the first always)
  double widest = 0.0;
  for (std::size_t i = 0; i < nx; ++i) widest = std::max(widest, font().width(study.value_label(0, i), 13));
  const auto every_x = static_cast<std::size_t>(std::ceil((widest + 6) / cw));
  const auto every_y = static_cast<std::size_t>(std::ceil(1.3 * 13 / ch));
  for (std::size_t i = 0; i < nx; i += std::max<std::size_t>(1, every_x))
    font().draw(list, study.value_label(0, i), {box.x0 + cw * (static_cast<double>(i) + 0.5), box.y1 + 8}, 13,
                colors::text, Align::center, VAlign::top);
  for (std::size_t j = 0; j < ny; j += std::max<std::size_t>(1, every_y))
    font().draw(list, study.value_label(1, j), {box.x0 - 8, box.y1 - ch * (static_cast<double>(j) + 0.5)}, 13,
                colors::text, Align::right, VAlign::middle);
  font().draw(list, study.spec().axes[0].key, {0.5 * (box.x0 + box.x1), box.y1 + 32}, 15, colors::text, Align::center,
              VAlign::top);
  font().draw(list, study.spec().axes[1].key, {box.x0, box.y0 - 6}, 14, colors::text, Align::left, VAlign::bottom);
  font().draw(list, spec.title, {0.5 * (box.x0 + box.x1), box.y0 - 30}, 16, colors::text, Align::center,
              VAlign::bottom);
  // the colour bar
  const Box bar{box.x1 + 14, box.y0, box.x1 + 28, box.y1};
  list.colormap_rectangle({bar.x0, bar.y0}, {bar.x1, bar.y1}, 1, 1, 0, 0, 0);
  const std::vector<double> ticks = ticks_fitting(values.lo, values.hi, bar.height(), 5);
  for (double t : ticks) {
    if (t < values.lo || t > values.hi) continue;
    const double y = bar.y1 - bar.height() * (t - values.lo) / (values.hi - values.lo);
    list.line({bar.x1, y}, {bar.x1 + 4, y}, 1.2, colors::axis);
    font().draw(list, tick_label(t, ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0), {bar.x1 + 7, y}, 12, colors::text,
                Align::left, VAlign::middle);
  }
}

Figure heatmap_figure(const Study& study, const std::vector<GridPointStats>& stats, int width, int height) {
  Figure fig{"sweep_heatmap.png", {}};
  DrawList& list = fig.list;
  list.rectangle({0, 0}, {static_cast<double>(width), static_cast<double>(height)}, colors::background);
  const std::vector<HeatSpec> specs = heat_metrics(study);
  const double gap = 110, left = kLeft, right = 70, top = kTop + 30, bottom = kBottom;
  const double panel_width =
      (width - left - right - gap * static_cast<double>(specs.size() - 1)) / static_cast<double>(specs.size());
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const double x0 = left + static_cast<double>(k) * (panel_width + gap);
    heat_panel(list, study, stats, specs[k], {x0, top, x0 + panel_width - 30, height - bottom});
  }
  std::ostringstream subtitle;
  subtitle << study.size() << " runs of " << study.base().name;
  if (study.seeds_per_point() > 1)
    subtitle << " · mean over " << study.seeds_per_point() << " seeds (k/" << study.seeds_per_point()
             << " in a cell: over the k that reached it)";
  draw_title(list, font(), width, "Outcome over " + study.spec().axes[0].key + " × " + study.spec().axes[1].key,
             subtitle.str());
  return fig;
}

}  // namespace

std::vector<Figure> study_figures(const Study& study, const std::vector<GridPointStats>& stats, int width, int height) {
  std::vector<Figure> figures;
  figures.push_back(lines_figure(study, stats, width, height));
  const auto& axes = study.spec().axes;
  if (axes.size() == 2 && study.numeric(0) && study.numeric(1) && axes[0].values.size() > 1 &&
      axes[1].values.size() > 1)
    figures.push_back(heatmap_figure(study, stats, width, height));
  return figures;
}

}  // namespace swarmbox
