#include "swarmbox/render/compare_figures.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "figure_layout.hpp"
#include "headings.hpp"
#include "swarmbox/render/glyphs.hpp"

namespace swarmbox {
namespace {

// "1 run", "3 runs": the titles count what they draw
std::string runs_of(std::size_t n) { return std::to_string(n) + (n == 1 ? " run" : " runs"); }

// at most this many robots' paths per run in an overlay, and series per panel
constexpr std::size_t kOverlayPaths = 400, kPanelSeries = 50;
constexpr std::size_t kColumns = 4;  // small multiples per row
constexpr double kCellGap = 34, kLabelRoom = 22;

Color run_color(std::size_t r) {
  return robot_color(r);
}

bool same_obstacles(const std::vector<RunOnDisk>& runs) {
  for (const RunOnDisk& r : runs) {
    const auto& a = r.world.obstacles;
    const auto& b = runs[0].world.obstacles;
    if (a.size() != b.size()) return false;
    for (std::size_t j = 0; j < a.size(); ++j)
      if (a[j].center.x != b[j].center.x || a[j].center.y != b[j].center.y || a[j].radius != b[j].radius) return false;
  }
  return true;
}

Range2 shared_extent(const std::vector<RunOnDisk>& runs) {
  Range2 e;
  for (const RunOnDisk& r : runs) {
    const Range2 one = world_extent(r.world, r.record);
    e.x.include(one.x);
    e.y.include(one.y);
  }
  return e;
}

// The grid of small multiples: one cell per run, kColumns to a row, each cell's box inside margins.
std::vector<Box> cells(std::size_t count, int width, int height) {
  const std::size_t cols = std::min(count, kColumns), rows = (count + cols - 1) / cols;
  const double w = (width - kLeft - kRight - kCellGap * static_cast<double>(cols - 1)) / static_cast<double>(cols);
  const double h = (height - kTop - kBottom - kCellGap * static_cast<double>(rows - 1)) / static_cast<double>(rows);
  std::vector<Box> boxes;
  for (std::size_t k = 0; k < count; ++k) {
    const double x0 = kLeft + static_cast<double>(k % cols) * (w + kCellGap);
    const double y0 = kTop + static_cast<double>(k / cols) * (h + kCellGap);
    boxes.push_back({x0, y0 + kLabelRoom, x0 + w, y0 + h});
  }
  return boxes;
}

// Small multiples are as tall as they need: a row of cells keeps the single figure's proportions.
int grid_height(std::size_t count, int width, int height, double rows_per_cell) {
  const std::size_t cols = std::min(count, kColumns), rows = (count + cols - 1) / cols;
  const double cell_w = (width - kLeft - kRight) / static_cast<double>(cols);
  const double cell_h =
      std::max(160.0 * rows_per_cell, std::min(cell_w * 0.75 * rows_per_cell, height - kTop - kBottom + 0.0));
  const double h = kTop + kBottom + static_cast<double>(rows) * (cell_h + kCellGap);
  return static_cast<int>(std::ceil(std::max(h, static_cast<double>(height)) / 2)) * 2;
}

void cell_label(DrawList& list, const Box& box, const std::string& label, Color color) {
  list.rectangle({box.x0, box.y0 - kLabelRoom + 6}, {box.x0 + 12, box.y0 - kLabelRoom + 18}, color);
  font().draw(list, label, {box.x0 + 18, box.y0 - kLabelRoom + 12}, 14, colors::text, Align::left, VAlign::middle);
}

void draw_obstacles(DrawList& list, const World& world, const Axes& axes, bool outline_in, Color color) {
  for (const Obstacle& o : world.obstacles) {
    const Vec2 c = axes.to_pixel(o.center);
    const double r = o.radius * axes.pixels_per_unit();
    if (!outline_in) {
      draw_obstacle(list, c, r, o.radius == 0.0);
    } else if (o.radius == 0.0) {  // a point obstacle: its ×, in the run's colour as the legend says
      constexpr double kArm = 6.0;
      list.line(c - Vec2{kArm, kArm}, c + Vec2{kArm, kArm}, 2.5, color);
      list.line(c - Vec2{kArm, -kArm}, c + Vec2{kArm, -kArm}, 2.5, color);
    } else {
      list.circle(c, r, 2.0, color);  // each run's own obstacle, outlined in its colour
    }
  }
}

std::vector<Vec2> predicted_points(const Json& summary) {
  std::vector<Vec2> points;
  if (summary.contains("consensus"))
    for (const auto& p : summary["consensus"]["predicted"]["points"]) points.push_back({p[0], p[1]});
  return points;
}

Figure overlaid_trajectories(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels, int width,
                             int height, const std::string& subtitle, double right) {
  Figure fig{"compare_trajectories.png", {}};
  DrawList& list = fig.list;
  const Range2 extent = shared_extent(runs);
  const Axes axes({kLeft, kTop, width - right, height - kBottom}, extent.x, extent.y, true);
  axes.draw_background(list);
  const bool shared = same_obstacles(runs);
  std::vector<LegendEntry> legend;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Record& rec = runs[r].record;
    const auto robots = shown_robots(rec.robots(), kOverlayPaths);
    for (std::size_t i : robots)
      axes.draw_line(list, path(rec, i), robots.size() > 50 ? 1.0 : 2.0, with_alpha(run_color(r), 0.85));
    legend.push_back({labels[r], run_color(r), LegendEntry::line});
  }
  for (std::size_t r = 0; r < runs.size(); ++r)
    if (r == 0 || !shared) draw_obstacles(list, runs[r].world, axes, !shared, run_color(r));
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Record& rec = runs[r].record;
    const double size = robot_glyph_size(runs[r].world.robots[0].radius * axes.pixels_per_unit());
    for (std::size_t i : shown_robots(rec.robots(), kOverlayPaths)) {
      const std::size_t first = rec.at(0, i), last = rec.at(rec.samples() - 1, i);
      list.circle(axes.to_pixel({rec.x[first], rec.y[first]}), size, 1.6, mix(run_color(r), colors::black, 0.3));
      list.disc(axes.to_pixel({rec.x[last], rec.y[last]}), size, run_color(r));
    }
    if (const auto goal = goal_of(runs[r].world)) draw_goal(list, axes.to_pixel(*goal));
    for (Vec2 p : predicted_points(runs[r].summary)) draw_meeting_point(list, axes.to_pixel(p));
  }
  legend.push_back({"start", colors::axis, LegendEntry::ring});
  legend.push_back({"end", colors::axis, LegendEntry::disc});
  if (goal_of(runs[0].world)) legend.push_back({"goal", colors::goal, LegendEntry::target});
  if (!predicted_points(runs[0].summary).empty())
    legend.push_back({width < kRoomyWidth ? "predicted point" : "predicted meeting point", colors::meeting,
                      LegendEntry::diamond});
  if (!shared) legend.push_back({"obstacles: each run's, in its colour", colors::obstacle, LegendEntry::ring});
  axes.draw_frame(list, font(), "x [m]", "y [m]");
  if (right > kRight)
    axes.draw_legend_outside(list, font(), legend);
  else
    axes.draw_legend(list, font(), legend);
  draw_title(list, font(), width, "Trajectories of " + runs_of(runs.size()), subtitle);
  return fig;
}

Figure trajectory_multiples(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels, int width,
                            int height, const std::string& subtitle) {
  const int h = grid_height(runs.size(), width, height, 1.0);
  Figure fig{"compare_trajectories.png", {}, h};
  DrawList& list = fig.list;
  const Range2 extent = shared_extent(runs);
  const std::vector<Box> boxes = cells(runs.size(), width, h);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Axes axes(boxes[r], extent.x, extent.y, true);
    axes.draw_background(list);
    const Record& rec = runs[r].record;
    const auto robots = shown_robots(rec.robots(), kOverlayPaths);
    for (std::size_t i : robots) axes.draw_line(list, path(rec, i), 1.2, with_alpha(robot_color(i), 0.9));
    draw_obstacles(list, runs[r].world, axes, false, colors::obstacle);
    if (const auto goal = goal_of(runs[r].world)) draw_goal(list, axes.to_pixel(*goal));
    for (std::size_t i : robots) {
      const std::size_t last = rec.at(rec.samples() - 1, i);
      list.disc(axes.to_pixel({rec.x[last], rec.y[last]}), 2.5, robot_color(i));
    }
    axes.draw_frame(list, font(), r + kColumns >= runs.size() ? "x [m]" : "", r % kColumns == 0 ? "y [m]" : "");
    cell_label(list, boxes[r], labels[r] + " · " + std::to_string(rec.robots()) + " robots", run_color(r));
  }
  draw_title(list, font(), width, "Trajectories of " + std::to_string(runs.size()) + " runs (shared axes)", subtitle);
  return fig;
}

// Two quantities of every robot over time, one cell per run, the upper and lower panels sharing
// their ranges across all runs.
using Column = Record::Series Record::*;

// One robot's series as the lines a panel draws; headings as the run's own figures show them, held
// at rest and wrapped, cut where they pass ±π.
std::vector<std::vector<Vec2>> panel_lines(const Record& r, Column c, std::size_t i, bool heading, bool hold) {
  if (heading) return angle_pieces(r.time, shown_headings(r, i, false, hold));
  std::vector<Vec2> points(r.samples());
  for (std::size_t k = 0; k < r.samples(); ++k) points[k] = {r.time[k], (r.*c)[r.at(k, i)]};
  return {points};
}

Figure series_multiples(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels, int width,
                        int height, const std::string& file, const std::string& title, Column top,
                        const std::string& top_title, Column bottom, const std::string& bottom_title,
                        bool bottom_is_heading, const std::string& subtitle) {
  const int h = grid_height(runs.size(), width, height, 1.2);
  Figure fig{file, {}, h};
  DrawList& list = fig.list;
  Range t, upper, lower;
  for (const RunOnDisk& run : runs) {
    const Record& r = run.record;
    t.include(r.time.front());
    t.include(r.time.back());
    for (std::size_t i : shown_robots(r.robots(), kPanelSeries))
      for (std::size_t k = 0; k < r.samples(); ++k) {
        upper.include((r.*top)[r.at(k, i)]);
        if (!bottom_is_heading) lower.include((r.*bottom)[r.at(k, i)]);
      }
  }
  if (!(t.hi > t.lo)) t.hi = t.lo + 1e-9;
  upper = upper.padded(0.05);
  lower = bottom_is_heading ? Range{-M_PI - 0.1, M_PI + 0.1} : lower.padded(0.05);
  const std::vector<Box> boxes = cells(runs.size(), width, h);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Box& b = boxes[r];
    const double mid = 0.5 * (b.y0 + b.y1);
    const Axes a({b.x0, b.y0, b.x1, mid - 8}, t, upper), c({b.x0, mid + 8, b.x1, b.y1}, t, lower);
    a.draw_background(list);
    c.draw_background(list);
    const Record& rec = runs[r].record;
    for (std::size_t i : shown_robots(rec.robots(), kPanelSeries)) {
      const bool hold = holds_heading_at_rest(runs[r].world);
      for (const auto& line : panel_lines(rec, top, i, false, hold)) a.draw_line(list, line, 1.6, robot_color(i));
      for (const auto& line : panel_lines(rec, bottom, i, bottom_is_heading, hold))
        c.draw_line(list, line, 1.6, robot_color(i));
    }
    const bool left = r % kColumns == 0, last_row = r + kColumns >= runs.size();
    a.draw_frame(list, font(), "", left ? top_title : "", false);
    c.draw_frame(list, font(), last_row ? "time t [s]" : "", left ? bottom_title : "", true);
    cell_label(list, b, labels[r], run_color(r));
  }
  draw_title(list, font(), width, title + " (shared axes)", subtitle);
  return fig;
}

// Consensus: the disagreement of each run with its predicted decay; flocking: the velocity
// disagreement. One log axis.
Figure disagreement_overlay(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels, int width,
                            int height, const std::string& subtitle, bool consensus, double right) {
  Figure fig{"compare_disagreement.png", {}};
  DrawList& list = fig.list;
  constexpr double kFloor = 1e-16;
  const char* column = consensus ? "disagreement" : "velocity_disagreement";
  Range t, y;
  for (const RunOnDisk& run : runs) {
    const auto& time = run.metrics.at("t");
    const auto& d = run.metrics.at(column);
    for (std::size_t k = 0; k < time.size(); ++k) {
      t.include(time[k]);
      if (std::isfinite(d[k])) y.include(std::log10(std::max(d[k], kFloor)));
    }
  }
  if (y.empty()) y = {-1, 1};
  if (!(t.hi > t.lo)) t.hi = t.lo + 1e-9;
  Axes axes({kLeft, kTop, width - right, height - kBottom}, t, {std::floor(y.lo - 0.3), std::ceil(y.hi + 0.3)});
  axes.set_log_y();
  axes.draw_background(list);
  std::vector<LegendEntry> legend;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const auto& time = runs[r].metrics.at("t");
    const auto& d = runs[r].metrics.at(column);
    std::vector<Vec2> curve;
    for (std::size_t k = 0; k < time.size(); ++k)
      if (std::isfinite(d[k])) curve.push_back({time[k], std::log10(std::max(d[k], kFloor))});
    std::string entry = labels[r];
    std::vector<Vec2> predicted;  // dashed over the measured curve: visible where they agree
    if (consensus && runs[r].summary.contains("consensus")) {
      // the predicted decay from where the run started, d₀·e^(−rate·t), as disagreement.png draws it
      const Json& c = runs[r].summary["consensus"];
      const double rate =
          c["predicted"]["rate_discrete"].is_number() ? c["predicted"]["rate_discrete"].get<double>() : NAN;
      const Json& window = c["measured"]["fit_window"];
      if (std::isfinite(rate) && rate > 0 && window.is_array() && window[0].is_number() && !curve.empty()) {
        for (double tt : {curve.front().x, t.hi})
          predicted.push_back({tt, curve.front().y - rate * (tt - curve.front().x) / std::log(10.0)});
        std::ostringstream s;
        s << std::setprecision(3) << " (predicted " << rate << "/s";
        // a rate set by contact, not the graph, is not put beside the prediction as if it were one
        const bool comparable = !c["measured"].contains("rate_comparable") || c["measured"]["rate_comparable"] == true;
        const Json& m = c["measured"];
        // the consensus analysis's own words for why (rate_not_comparable_label)
        if (!comparable && m.contains("rate_not_comparable_label") && m["rate_not_comparable_label"].is_string())
          s << ", " << m["rate_not_comparable_label"].get<std::string>();
        else if (!comparable)
          s << ", not comparable";
        else if (c["measured"]["rate"].is_number())
          s << ", measured " << c["measured"]["rate"].get<double>() << "/s";
        if (width >= kRoomyWidth) entry += s.str() + ")";  // in a column, the rates are the summary's
      }
    }
    axes.draw_line(list, curve, 2.2, run_color(r));
    axes.draw_line(list, predicted, 1.6, mix(run_color(r), colors::black, 0.35), Stroke::dashed);
    legend.push_back({entry, run_color(r), LegendEntry::line});
  }
  if (consensus)
    legend.push_back({width < kRoomyWidth ? "dashed: predicted" : "dashed: each run's predicted decay", colors::axis, LegendEntry::dashed});
  axes.draw_frame(list, font(), "time t [s]",
                  consensus ? "disagreement max ‖p_i − centroid‖ [m]" : "velocity disagreement max ‖v_i − v̄‖ [m/s]");
  if (right > kRight)
    axes.draw_legend_outside(list, font(), legend);
  else
    axes.draw_legend(list, font(), legend, true, true);  // decays leave the lower left empty
  draw_title(list, font(), width,
             consensus ? "Disagreement of " + runs_of(runs.size())
                       : "Velocity disagreement of " + runs_of(runs.size()),
             subtitle);
  return fig;
}

// compare_metrics.png: each metric every run measured, a panel of its own, a line per run
Figure metrics_overlay(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels,
                       const std::vector<std::string>& names, int width, int height, const std::string& subtitle) {
  constexpr std::size_t kMaxPanels = 6;
  Figure fig{"compare_metrics.png", {}};
  DrawList& list = fig.list;
  const std::size_t shown = std::min(names.size(), kMaxPanels);
  Range t;
  std::vector<Range> ys(shown);
  for (std::size_t p = 0; p < shown; ++p) {
    for (const RunOnDisk& run : runs) {
      const auto& time = run.metrics.at("t");
      const auto& v = run.metrics.at(names[p]);
      for (std::size_t k = 0; k < time.size(); ++k)
        if (std::isfinite(v[k])) t.include(time[k]), ys[p].include(v[k]);
    }
    if (ys[p].empty()) ys[p] = {0.0, 1.0};
    if (ys[p].hi - ys[p].lo < 1e-12 * std::max(1.0, std::abs(ys[p].hi))) ys[p] = {ys[p].lo - 0.5, ys[p].hi + 0.5};
    ys[p] = ys[p].padded(0.06);
  }
  if (!(t.hi > t.lo)) t = {t.empty() ? 0.0 : t.lo, (t.empty() ? 0.0 : t.lo) + 1e-9};
  const std::vector<Axes> panels = stacked_panels(list, width, height, t, ys);
  std::vector<LegendEntry> legend;
  for (std::size_t r = 0; r < runs.size(); ++r) legend.push_back({labels[r], run_color(r), LegendEntry::line});
  for (std::size_t p = 0; p < panels.size(); ++p) {
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const auto& time = runs[r].metrics.at("t");
      const auto& v = runs[r].metrics.at(names[p]);
      std::vector<Vec2> curve;
      for (std::size_t k = 0; k < time.size(); ++k)
        if (std::isfinite(v[k])) curve.push_back({time[k], v[k]});
      panels[p].draw_line(list, curve, 2.2, run_color(r));
    }
    const bool last = bottom_of_column(panels, p);
    panels[p].draw_frame(list, font(), last ? "time t [s]" : "", names[p], last);
    if (p == 0) panels[p].draw_legend(list, font(), legend);
  }
  std::string note = subtitle;
  if (names.size() > shown) note += " · " + std::to_string(names.size() - shown) + " more metrics in each metrics.csv";
  draw_title(list, font(), width, "Metrics of " + runs_of(runs.size()), note);
  return fig;
}

}  // namespace

std::vector<std::string> shared_metrics(const std::vector<RunOnDisk>& runs) {
  std::vector<std::string> names;
  if (runs.empty()) return names;
  const auto has = [](const RunOnDisk& r, const std::string& name) {
    return r.summary.contains("metrics") && r.summary["metrics"].is_object() && r.summary["metrics"].contains(name) &&
           r.metrics.count("t") && r.metrics.count(name);
  };
  if (!runs[0].summary.contains("metrics") || !runs[0].summary["metrics"].is_object()) return names;
  for (const auto& [name, block] : runs[0].summary["metrics"].items())
    if (std::all_of(runs.begin(), runs.end(), [&](const RunOnDisk& r) { return has(r, name); }))
      names.push_back(name);
  return names;
}

std::string run_kind(const World& world) {
  return controller_type(world.controller);
}

std::string analysis_of(const RunOnDisk& run) {
  for (const auto& [analysis, column] : {std::pair<const char*, const char*>{"consensus", "disagreement"},
                                         std::pair<const char*, const char*>{"flocking", "velocity_disagreement"}})
    if (run.summary.contains(analysis) && run.metrics.count("t") && run.metrics.count(column)) return analysis;
  return "";
}

std::string shared_analysis(const std::vector<RunOnDisk>& runs) {
  const std::string shared = runs.empty() ? std::string() : analysis_of(runs[0]);
  for (const RunOnDisk& r : runs)
    if (analysis_of(r) != shared) return "";
  return shared;
}

std::string driver_of(const RunOnDisk& run) {
  const auto it = run.summary.find("controller");
  return it != run.summary.end() && it->is_string() ? it->get<std::string>() : run_kind(run.world);
}

std::string comparison_kind(const std::vector<RunOnDisk>& runs) {
  for (const RunOnDisk& r : runs)
    if (driver_of(r) != driver_of(runs.front())) return "mixed";
  return runs.empty() ? std::string() : driver_of(runs.front());
}

std::vector<Figure> compare_figures(const std::vector<RunOnDisk>& runs, const std::vector<std::string>& labels,
                                    int width, int height, const std::string& subtitle) {
  if (runs.empty()) throw std::invalid_argument("nothing to compare: no runs given");
  if (labels.size() != runs.size())
    throw std::invalid_argument(std::to_string(labels.size()) + " labels for " + std::to_string(runs.size()) + " runs");
  const bool share_robots = std::all_of(
      runs.begin(), runs.end(), [&](const RunOnDisk& r) { return r.record.robots() == runs[0].record.robots(); });
  std::vector<Figure> figures;
  figures.push_back(share_robots ? with_legend_beside(width, [&](double right) {
                                    return overlaid_trajectories(runs, labels, width, height, subtitle, right);
                                  })
                                 : trajectory_multiples(runs, labels, width, height, subtitle));
  figures.push_back(series_multiples(runs, labels, width, height, "compare_positions.png", "Positions over time",
                                     &Record::x, "x(t) [m]", &Record::y, "y(t) [m]", false, subtitle));
  const bool unicycles = std::all_of(runs.begin(), runs.end(), [](const RunOnDisk& r) {
    return std::all_of(r.world.robots.begin(), r.world.robots.end(),
                       [](const Robot& b) { return has_heading(b.model); });
  });
  if (unicycles)
    figures.push_back(series_multiples(runs, labels, width, height, "compare_velocities.png",
                                       "Forward velocity and heading over time", &Record::speed, "forward velocity v(t) [m/s]", &Record::heading,
                                       "θ(t) [rad]", true, subtitle));
  else
    figures.push_back(series_multiples(runs, labels, width, height, "compare_velocities.png", "Velocities over time",
                                       &Record::vx, "vx(t) [m/s]", &Record::vy, "vy(t) [m/s]", false, subtitle));
  // the disagreement of every run, when they all carry the same analysis, whoever drove them
  if (const std::string shared = shared_analysis(runs); !shared.empty()) {
    figures.push_back(with_legend_beside(width, [&](double right) {
      return disagreement_overlay(runs, labels, width, height, subtitle, shared == "consensus", right);
    }));
  } else {
    // said, not silently left out: which runs keep the figure from being drawn
    std::string with, without;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      std::string& list = analysis_of(runs[r]).empty() ? without : with;
      list += (list.empty() ? "" : ", ") + labels[r];
    }
    if (!with.empty())
      std::cerr << "note: no compare_disagreement.png: " << without
                << " carries no consensus or flocking disagreement (metrics.csv with its column) that " << with
                << " does\n";
  }
  if (const std::vector<std::string> names = shared_metrics(runs); !names.empty())
    figures.push_back(metrics_overlay(runs, labels, names, width, height, subtitle));
  return figures;
}

}  // namespace swarmbox
