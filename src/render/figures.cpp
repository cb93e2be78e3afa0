#include "swarmbox/render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "figure_layout.hpp"
#include "user_drawings.hpp"
#include "headings.hpp"
#include "reference_path.hpp"
#include "swarmbox/control/potential.hpp"
#include "swarmbox/outputs/atomic_file.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/render/glyphs.hpp"
#include "swarmbox/render/plot.hpp"
#include "swarmbox/render/pdf_figure.hpp"
#include "swarmbox/render/svg.hpp"

namespace swarmbox {
namespace {

// time series draw at most this many robots; legends list robots only up to kLegendRobots
constexpr std::size_t kMaxSeries = 100, kLegendRobots = 8, kMaxPaths = 1000;
// up to this many robots each line is read on its own: past ten colours they differ by stroke too;
// more are a cloud, drawn solid
constexpr std::size_t kStrokedRobots = 30;

Stroke robot_stroke(std::size_t shown, std::size_t i) {
  return shown <= kStrokedRobots ? series_stroke(i) : Stroke::solid;
}

std::string robots_note(std::size_t shown, std::size_t n) {
  if (shown == n) return "";
  std::ostringstream s;
  s << " (" << shown << " of " << n << " robots shown)";
  return s.str();
}

std::vector<Vec2> series(const Record& r, std::size_t robot, const Record::Series& values) {
  std::vector<Vec2> points(r.samples());
  for (std::size_t k = 0; k < r.samples(); ++k) points[k] = {r.time[k], values[r.at(k, robot)]};
  return points;
}

Range value_range(const Record& r, const std::vector<std::size_t>& robots, const Record::Series& values) {
  Range range;
  for (std::size_t k = 0; k < r.samples(); ++k)
    for (std::size_t i : robots) range.include(values[r.at(k, i)]);
  return range.padded(0.05);
}

Range time_range(const Record& r) {
  return {r.time.front(), std::max(r.time.back(), r.time.front() + 1e-9)};
}

const PotentialFieldSpec* potential_field(const World& w) {
  return std::get_if<PotentialFieldSpec>(&w.controller);
}

void draw_obstacles_and_goal(DrawList& list, const World& world, const Axes& axes) {
  for (const WallSegment& w : wall_segments(world)) draw_wall(list, axes.to_pixel(w.from), axes.to_pixel(w.to));
  for (const Obstacle& o : world.obstacles)
    draw_obstacle(list, axes.to_pixel(o.center), o.radius * axes.pixels_per_unit(), o.radius == 0.0);
  if (const auto goal = goal_of(world)) draw_goal(list, axes.to_pixel(*goal));
}

// Each robot's own goal, over its end glyph so an arrival shows (drawn after the robots).
void draw_robot_goals(DrawList& list, const World& world, const Axes& axes) {
  for (const Vec2& g : robot_goals(world)) draw_robot_goal(list, axes.to_pixel(g));
}

// the consensus point(s) theory predicts
void draw_predicted_points(DrawList& list, const RunResult* result, const Axes& axes) {
  if (!result || !result->consensus) return;
  for (Vec2 p : result->consensus->predicted.points) draw_meeting_point(list, axes.to_pixel(p));
}

// the reference path: thin and dashed, under the robots' paths
Color reference_color() {
  return with_alpha(colors::axis, 0.7);
}

void draw_reference(DrawList& list, const ReferenceCircle& c, const Axes& axes) {
  constexpr int kDashes = 90;  // dash and gap alternate round the circle
  for (int k = 0; k < 2 * kDashes; k += 2) {
    std::vector<Vec2> dash;
    for (int s = 0; s <= 4; ++s) {
      const double a = 2 * M_PI * (k + s / 4.0) / (2 * kDashes);
      dash.push_back(c.centre + c.radius * Vec2{std::cos(a), std::sin(a)});
    }
    axes.draw_line(list, dash, 1.5, reference_color());
  }
}

// `compact`: the short labels a column's figure has room for (the numbers are the summary's)
std::vector<LegendEntry> scene_legend(const World& world, const std::vector<std::size_t>& robots,
                                      const RunResult* result = nullptr,
                                      const std::optional<ReferenceCircle>& reference = std::nullopt,
                                      bool compact = false) {
  std::vector<LegendEntry> entries;
  if (robots.size() <= kLegendRobots)
    for (std::size_t i : robots)
      entries.push_back({robot_label(world, i), robot_color(i), legend_kind(robot_stroke(robots.size(), i))});
  const bool unicycles = has_heading(world.robots[0].model);
  entries.push_back({"start", colors::axis, unicycles ? LegendEntry::hollow_triangle : LegendEntry::ring});
  entries.push_back({"end", colors::axis, unicycles ? LegendEntry::triangle : LegendEntry::disc});
  if (goal_of(world)) entries.push_back({"goal", colors::goal, LegendEntry::target});
  if (!robot_goals(world).empty()) entries.push_back({"each robot's goal", colors::goal, LegendEntry::cross});
  if (reference) {
    std::ostringstream label;
    label << "reference circle";
    if (!compact) label << ", R = " << reference->radius << " m";
    entries.push_back({label.str(), reference_color(), LegendEntry::dashed});
  }
  const bool points =
      std::any_of(world.obstacles.begin(), world.obstacles.end(), [](const Obstacle& o) { return o.radius == 0; });
  const bool circles =
      std::any_of(world.obstacles.begin(), world.obstacles.end(), [](const Obstacle& o) { return o.radius > 0; });
  if (circles) entries.push_back({"obstacle", colors::obstacle, LegendEntry::disc});
  if (has_walls(world))
    entries.push_back({world.arena ? "arena wall" : "wall", mix(colors::obstacle, colors::black, 0.4), LegendEntry::line});
  if (points) entries.push_back({"point obstacle", colors::black, LegendEntry::cross});
  // a prediction named as one: robots that repel gather round the point without meeting there
  if (result && result->consensus && !result->consensus->predicted.points.empty())
    entries.push_back({result->consensus->repulsion ? (compact ? "predicted centre (apart)"
                                                                : "predicted centre (they gather round it, apart)")
                       : result->consensus->predicted.points.size() > 1 ? (compact ? "predicted points" : "predicted meeting points")
                                                                        : (compact ? "predicted point" : "predicted meeting point"),
                       colors::meeting, LegendEntry::diamond});
  return entries;
}

// Initial state hollow with a heading (or velocity) arrow, final state filled.
void draw_start_and_end(DrawList& list, const World& world, const Record& r, const Axes& axes, std::size_t i) {
  const Model model = world.robots[i].model;
  const double size = robot_glyph_size(world.robots[i].radius * axes.pixels_per_unit());
  const std::size_t first = r.at(0, i), last = r.at(r.samples() - 1, i);
  const Color color = robot_color(i);
  const Vec2 p0 = axes.to_pixel({r.x[first], r.y[first]});
  const double theta0 = r.start_heading(i);
  list.arrow(p0, p0 + 3.2 * size * Vec2{std::cos(theta0), -std::sin(theta0)}, 1.8, 8, mix(color, colors::black, 0.3));
  draw_robot(list, model, p0, size, theta0, color, false);
  // the heading it had when it came to rest, not where a turning law spun it since; a pose law's last
  const double theta1 = shown_end_heading(r, i, holds_heading_at_rest(world));
  draw_robot(list, model, axes.to_pixel({r.x[last], r.y[last]}), size, theta1, color, true);
  // its velocity at the end, where it still moves: a robot at rest has none to show
  const bool moving = last < r.vx.size() && std::hypot(double{r.vx[last]}, double{r.vy[last]}) >= kRestSpeed;
  if (model == Model::double_integrator && moving) {
    const Vec2 p1 = axes.to_pixel({r.x[last], r.y[last]});
    list.arrow(p1, p1 + 3.2 * size * Vec2{std::cos(theta1), -std::sin(theta1)}, 1.8, 8, mix(color, colors::black, 0.3));
  }
}

// Where each pair first touched (the collision monitor's), a ring in the contact colour round the
// robot then — the first kMaxContactMarks pairs; how many it drew.
constexpr std::size_t kMaxContactMarks = 100;
std::size_t draw_first_contacts(DrawList& list, const World& world, const Record& r, const RunResult* result,
                                const Axes& axes) {
  if (!result || r.samples() == 0) return 0;
  // (kMaxContactMarks is the legend's too)
  std::size_t drawn = 0;
  for (const PairContacts& c : result->collisions.pairs) {
    if (drawn == kMaxContactMarks) break;
    if (c.pair.a >= r.robots()) continue;
    // the recorded sample nearest the step it touched at
    const double t = static_cast<double>(c.first_step) * world.time.dt;
    const auto after = std::lower_bound(r.time.begin(), r.time.end(), t);
    std::size_t k = static_cast<std::size_t>(std::min<std::ptrdiff_t>(after - r.time.begin(), static_cast<std::ptrdiff_t>(r.samples()) - 1));
    if (k > 0 && t - r.time[k - 1] < r.time[k] - t) --k;
    const std::size_t at = r.at(k, c.pair.a);
    const double size = robot_glyph_size(world.robots[c.pair.a].radius * axes.pixels_per_unit());
    list.circle(axes.to_pixel({r.x[at], r.y[at]}), size + 3, 1.6, colors::collision);
    ++drawn;
  }
  return drawn;
}

// How the bottom panel of a two-panel figure shows headings (unused for other series).
enum class Angles { none, wrapped, unwrapped };

// Two stacked panels sharing the time axis. With `angles`, the bottom series are headings as
// shown_headings() gives them, wrapped ones cut where they pass ±π.
Figure two_panel_figure(const World& world, const Record& r, int width, int height, const std::string& file,
                        const std::string& title, const Record::Series& top, const std::string& top_title,
                        const Record::Series& bottom, const std::string& bottom_title,
                        Angles angles = Angles::none) {
  Figure fig{file, {}};
  DrawList& list = fig.list;
  const auto robots = shown_robots(r.robots(), kMaxSeries);
  std::vector<std::vector<double>> headings;
  Range bottom_range;
  if (angles == Angles::none) {
    bottom_range = value_range(r, robots, bottom);
  } else {
    for (std::size_t i : robots) {
      headings.push_back(shown_headings(r, i, angles == Angles::unwrapped, holds_heading_at_rest(world)));
      for (double v : headings.back()) bottom_range.include(v);
    }
    if (angles == Angles::wrapped) bottom_range = {-M_PI, M_PI};
    bottom_range = bottom_range.padded(0.05);
  }
  // the legend in a corner clear of the upper panel's lines, else outside, right of the panels
  std::vector<LegendEntry> entries;
  if (robots.size() <= kLegendRobots && robots.size() > 1)
    for (std::size_t i : robots)
      entries.push_back({robot_label(world, i), robot_color(i), legend_kind(robot_stroke(robots.size(), i))});
  std::vector<Vec2> upper_data;
  for (std::size_t i : robots)
    for (Vec2 p : series(r, i, top)) upper_data.push_back(p);
  double right = kRight;
  {
    DrawList scratch;
    const Axes trial = stacked_axes(scratch, width, height, time_range(r), value_range(r, robots, top), bottom_range).first;
    if (!trial.legend_fits_clear_of(font(), entries, upper_data)) right = legend_room(font(), entries);
  }
  const auto [upper, lower] =
      stacked_axes(list, width, height, time_range(r), value_range(r, robots, top), bottom_range, right);
  const double line_width = robots.size() > 20 ? 1.2 : 2.2;
  for (std::size_t n = 0; n < robots.size(); ++n) {
    const std::size_t i = robots[n];
    const Stroke stroke = robot_stroke(robots.size(), i);
    upper.draw_line(list, series(r, i, top), line_width, robot_color(i), stroke);
    if (angles == Angles::none) {
      lower.draw_line(list, series(r, i, bottom), line_width, robot_color(i), stroke);
      continue;
    }
    std::vector<std::vector<Vec2>> pieces;
    if (angles == Angles::wrapped) {
      pieces = angle_pieces(r.time, headings[n]);
    } else {
      pieces.emplace_back();
      for (std::size_t k = 0; k < r.samples(); ++k) pieces.back().push_back({r.time[k], headings[n][k]});
    }
    for (const auto& piece : pieces) lower.draw_line(list, piece, line_width, robot_color(i), stroke);
  }
  upper.draw_frame(list, font(), "", top_title, false);
  lower.draw_frame(list, font(), "time t [s]", bottom_title);
  if (right > kRight)
    upper.draw_legend_outside(list, font(), entries);
  else if (!entries.empty())
    upper.draw_legend_clear_of(list, font(), entries, upper_data);
  draw_title(list, font(), width, title + robots_note(robots.size(), r.robots()), describe_run(world));
  return fig;
}

// Marching squares on one cell: the segments where U crosses `level`.
void contour_cell(DrawList& list, const Vec2 corner[4], const double value[4], double level, Color color) {
  Vec2 crossings[4];
  int n = 0;
  for (int e = 0; e < 4; ++e) {
    const int a = e, b = (e + 1) % 4;
    if ((value[a] < level) == (value[b] < level)) continue;
    const double t = (level - value[a]) / (value[b] - value[a]);
    crossings[n++] = corner[a] + t * (corner[b] - corner[a]);
  }
  for (int k = 0; k + 1 < n; k += 2) list.line(crossings[k], crossings[k + 1], 1.0, color);
}

}  // namespace

Range2 world_extent(const World& world, const Record& r) {
  if (world.view) return {{world.view->min.x, world.view->max.x}, {world.view->min.y, world.view->max.y}};
  Range2 e;
  for (std::size_t k = 0; k < r.x.size(); ++k) {
    e.x.include(r.x[k]);
    e.y.include(r.y[k]);
  }
  for (const Obstacle& o : world.obstacles) {
    e.x.include(o.center.x - o.radius);
    e.x.include(o.center.x + o.radius);
    e.y.include(o.center.y - o.radius);
    e.y.include(o.center.y + o.radius);
  }
  if (const auto goal = goal_of(world)) {
    e.x.include(goal->x);
    e.y.include(goal->y);
  }
  include_user_shapes(world, e.x, e.y);
  for (const Vec2& g : robot_goals(world)) e.x.include(g.x), e.y.include(g.y);
  for (const WallSegment& w : wall_segments(world)) {
    e.x.include(w.from.x), e.y.include(w.from.y);
    e.x.include(w.to.x), e.y.include(w.to.y);
  }
  // the same margin on both axes, from the larger span
  const double span = std::max(e.x.hi - e.x.lo, e.y.hi - e.y.lo);
  const double margin = std::max(0.08 * span, 0.25);
  return {{e.x.lo - margin, e.x.hi + margin}, {e.y.lo - margin, e.y.hi + margin}};
}

Figure trajectories_figure(const World& world, const Record& r, int width, int height, const RunResult* result) {
  Figure fig{"trajectories.png", {}};
  DrawList& list = fig.list;
  const Range2 extent = world_extent(world, r);
  const auto robots = shown_robots(r.robots(), kMaxPaths);
  const std::optional<ReferenceCircle> reference = reference_circle(world, r);
  std::vector<LegendEntry> legend = scene_legend(world, robots, result, reference, width < kRoomyWidth);
  add_user_shapes_to_legend(legend, world, true);
  if (const std::size_t pairs = result ? result->collisions.pairs.size() : 0; pairs > 0)
    legend.push_back({pairs > kMaxContactMarks ? "first contact (" + std::to_string(kMaxContactMarks) + " of " +
                                                     std::to_string(pairs) + " pairs)"
                                               : std::string(pairs == 1 ? "where it touched" : "where each pair first touched"),
                      colors::collision, LegendEntry::ring});
  // the legend in a corner the paths, obstacles and goals leave free; where none does, beside the
  // plot, which narrows to make room (the scale stays the same on both axes)
  std::vector<Vec2> drawn;
  for (std::size_t i : robots)
    for (const Vec2& p : path(r, i)) drawn.push_back(p);
  for (const Obstacle& o : world.obstacles)
    for (const Vec2 d : {Vec2{0, 0}, Vec2{1, 0}, Vec2{-1, 0}, Vec2{0, 1}, Vec2{0, -1}})
      drawn.push_back(o.center + o.radius * d);
  for (const Vec2& g : robot_goals(world)) drawn.push_back(g);
  if (const auto goal = goal_of(world)) drawn.push_back(*goal);
  double right = kRight;
  const Axes trial({kLeft, kTop, width - kRight, height - kBottom}, extent.x, extent.y, true);
  if (!trial.legend_fits_clear_of(font(), legend, drawn) && width - legend_room(font(), legend) - kLeft > 0.3 * width)
    right = legend_room(font(), legend);
  const Axes axes({kLeft, kTop, width - right, height - kBottom}, extent.x, extent.y, true);
  axes.draw_background(list);
  const double line_width = robots.size() > 50 ? 1.0 : 2.0;
  for (std::size_t i : robots)
    axes.draw_line(list, path(r, i), line_width, with_alpha(robot_color(i), 0.9), robot_stroke(robots.size(), i));
  if (reference) draw_reference(list, *reference, axes);  // over the paths that track it, dashed: both show
  // obstacles over the paths: a path through an obstacle (euler, no repulsion) shows as such
  draw_obstacles_and_goal(list, world, axes);
  for (std::size_t i : robots) draw_start_and_end(list, world, r, axes, i);
  draw_first_contacts(list, world, r, result, axes);
  draw_robot_goals(list, world, axes);
  draw_predicted_points(list, result, axes);
  std::vector<Vec2> final_positions;
  for (std::size_t i = 0; i < r.robots() && r.samples() > 0; ++i)
    final_positions.push_back({r.x[r.at(r.samples() - 1, i)], r.y[r.at(r.samples() - 1, i)]});
  draw_user_shapes(list, world, [&](Vec2 p) { return axes.to_pixel(p); }, &final_positions);
  axes.draw_frame(list, font(), "x [m]", "y [m]");
  if (right > kRight)
    axes.draw_legend_outside(list, font(), legend);
  else
    axes.draw_legend_clear_of(list, font(), legend, drawn);
  draw_title(list, font(), width, "Trajectories" + robots_note(robots.size(), r.robots()), describe_run(world));
  return fig;
}

Figure positions_figure(const World& world, const Record& r, int width, int height) {
  return two_panel_figure(world, r, width, height, "positions.png", "Positions over time", r.x, "x(t) [m]", r.y,
                          "y(t) [m]");
}

Figure velocities_figure(const World& world, const Record& r, int width, int height, bool unwrap_angles) {
  const bool unicycles =
      std::all_of(world.robots.begin(), world.robots.end(), [](const Robot& b) { return has_heading(b.model); });
  if (unicycles)
    // v is signed (a unicycle backs up); a heading held at rest is said to be held
    return two_panel_figure(world, r, width, height, "velocities.png", "Forward velocity and heading over time", r.speed,
                            "forward velocity v(t) [m/s]", r.heading,
                            std::string(unwrap_angles ? "heading θ(t), unwrapped" : "heading θ(t) in (−π, π]") +
                                (holds_heading_at_rest(world) ? ", held at rest" : "") + " [rad]",
                            unwrap_angles ? Angles::unwrapped : Angles::wrapped);
  const bool applied = std::all_of(world.robots.begin(), world.robots.end(),
                                   [](const Robot& b) { return b.model == Model::single_integrator; });
  return two_panel_figure(world, r, width, height, "velocities.png",
                          applied ? "Applied velocity u(t) over time" : "Velocities over time", r.vx,
                          applied ? "ux(t) [m/s]" : "vx(t) [m/s]", r.vy, applied ? "uy(t) [m/s]" : "vy(t) [m/s]");
}

Figure field_figure(const World& world, const PotentialFieldSpec& spec, const Record& r, int width, int height) {
  Figure fig{"field.png", {}};
  DrawList& list = fig.list;
  constexpr double kColorbar = 90;
  const Range2 extent = world_extent(world, r);
  const Axes axes({kLeft, kTop, width - kRight - kColorbar, height - kBottom}, extent.x, extent.y, true);
  const Box& box = axes.box();

  // U on a grid of nodes about 6 px apart
  const int nx = std::max(8, static_cast<int>(box.width() / 6)), ny = std::max(8, static_cast<int>(box.height() / 6));
  std::vector<double> u(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  std::vector<Vec2> node_px(u.size());
  auto node = [&](int i, int j) { return static_cast<std::size_t>(j * (nx + 1) + i); };
  std::vector<double> finite;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const Vec2 px{box.x0 + box.width() * i / nx, box.y0 + box.height() * j / ny};
      const Vec2 p{axes.x_range().lo + (px.x - box.x0) / axes.pixels_per_unit(),
                   axes.y_range().hi - (px.y - box.y0) / axes.pixels_per_unit()};
      bool inside = false;
      for (const Obstacle& o : world.obstacles) inside |= norm(p - o.center) <= o.radius;
      const double value = inside ? INFINITY : potential(spec, world.obstacles, p);
      u[node(i, j)] = value;
      node_px[node(i, j)] = px;
      if (std::isfinite(value)) finite.push_back(value);
    }
  // the colour scale: clipped at the 90th percentile, so the poles at obstacles do not wash it out
  std::sort(finite.begin(), finite.end());
  const double lo = finite.empty() ? 0.0 : finite.front();
  double hi = finite.empty() ? 1.0 : finite[finite.size() * 9 / 10];
  if (!(hi > lo)) hi = lo + 1.0;
  // filled bands between the contour levels (like contourf): easier to read than a smooth ramp,
  // and they compress to a fraction of its size; the shader cuts the bands per pixel
  constexpr int kLevels = 14;
  auto level = [&](double v) { return std::clamp((std::min(v, hi) - lo) / (hi - lo), 0.0, 1.0); };

  axes.draw_background(list);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      list.colormap_rectangle(node_px[node(i, j)], node_px[node(i + 1, j + 1)], level(u[node(i, j)]),
                              level(u[node(i + 1, j)]), level(u[node(i + 1, j + 1)]), level(u[node(i, j + 1)]),
                              kLevels);
  // contour lines
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 corner[4] = {node_px[node(i, j)], node_px[node(i + 1, j)], node_px[node(i + 1, j + 1)],
                              node_px[node(i, j + 1)]};
      double value[4] = {u[node(i, j)], u[node(i + 1, j)], u[node(i + 1, j + 1)], u[node(i, j + 1)]};
      for (double& v : value) v = std::min(v, 2 * hi);
      for (int l = 1; l < kLevels; ++l)
        contour_cell(list, corner, value, lo + (hi - lo) * l / kLevels, with_alpha(colors::white, 0.45));
    }
  // normalized arrows of −∇U, the lab's draw_field
  const double spacing = 50.0;
  for (double py = box.y0 + spacing / 2; py < box.y1; py += spacing)
    for (double px = box.x0 + spacing / 2; px < box.x1; px += spacing) {
      const Vec2 p{axes.x_range().lo + (px - box.x0) / axes.pixels_per_unit(),
                   axes.y_range().hi - (py - box.y0) / axes.pixels_per_unit()};
      bool near = false;
      for (const Obstacle& o : world.obstacles) near |= norm(p - o.center) <= o.radius + 8 / axes.pixels_per_unit();
      const Vec2 g = -potential_gradient(spec, world.obstacles, p);
      const double s = norm(g);
      if (near || !(s > 0) || !std::isfinite(s)) continue;
      const Vec2 d = (0.36 * spacing / s) * Vec2{g.x, -g.y};
      list.arrow(Vec2{px, py} - d + Vec2{0.8, 0.8}, Vec2{px, py} + d + Vec2{0.8, 0.8}, 2.2, 7,
                 with_alpha(colors::black, 0.35));
      list.arrow(Vec2{px, py} - d, Vec2{px, py} + d, 1.5, 7, with_alpha(colors::white, 0.9));
    }
  draw_obstacles_and_goal(list, world, axes);
  const auto robots = shown_robots(r.robots(), kMaxPaths);
  for (std::size_t i : robots) {
    axes.draw_line(list, path(r, i), 4.5, with_alpha(colors::white, 0.8), robot_stroke(robots.size(), i));
    axes.draw_line(list, path(r, i), 2.5, robot_color(i), robot_stroke(robots.size(), i));
  }
  for (std::size_t i : robots) draw_start_and_end(list, world, r, axes, i);
  axes.draw_frame(list, font(), "x [m]", "y [m]");

  // colour bar
  // its title "U" above it, below the plot's top: clear of the subtitle
  const Box bar{box.x1 + 25, box.y0 + 24, box.x1 + 43, box.y1};
  list.colormap_rectangle({bar.x0, bar.y0}, {bar.x1, bar.y1}, 1, 1, 0, 0, kLevels);
  const auto ticks = ticks_fitting(lo, hi, bar.height(), 6);
  for (double t : ticks) {
    const double y = bar.y1 - bar.height() * (t - lo) / (hi - lo);
    list.line({bar.x1, y}, {bar.x1 + 4, y}, 1.2, colors::axis);
    font().draw(list, tick_label(t, ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0), {bar.x1 + 7, y}, 13, colors::text,
                Align::left, VAlign::middle);
  }
  font().draw(list, "U", {0.5 * (bar.x0 + bar.x1), bar.y0 - 8}, 15, colors::text, Align::center, VAlign::bottom);
  std::ostringstream note;
  note << describe_run(world) << "\ncolour clipped at U = " << std::setprecision(3) << hi << " (90th percentile)";
  draw_title(list, font(), width, "Potential field U and −∇U", note.str());
  return fig;
}

// drawn with the plot `right` px short of the right edge (with_legend_beside)
static Figure disagreement_figure(const World& world, const ConsensusOutcome& o, int width, int height, double right) {
  Figure fig{"disagreement.png", {}};
  DrawList& list = fig.list;
  // log10 of the disagreement, floored where the arithmetic ends
  constexpr double kFloor = 1e-16;
  std::vector<Vec2> measured;
  Range y;
  for (std::size_t k = 0; k < o.times.size(); ++k) {
    const double v = std::log10(std::max(o.disagreement[k], kFloor));
    measured.push_back({o.times[k], v});
    y.include(v);
  }
  const double tolerance = o.tolerance;
  if (tolerance > 0) y.include(std::log10(tolerance));
  const Range t{o.times.empty() ? 0.0 : o.times.front(), o.times.empty() ? 1.0 : std::max(o.times.back(), 1e-9)};
  Axes axes({kLeft, kTop, width - right, height - kBottom}, t, {std::floor(y.lo - 0.3), std::ceil(y.hi + 0.3)});
  axes.set_log_y();
  axes.draw_background(list);

  const ConsensusPrediction& p = o.predicted;
  const bool components = p.groups.size() > 1;  // the disagreement is each component's, about its own centroid
  // what is measured is the axis's title; the legend tells the lines apart
  std::vector<LegendEntry> legend{{"measured", robot_color(0), LegendEntry::line}};
  std::vector<Vec2> predicted;  // drawn dashed over the measurement: visible where the two agree
  std::ostringstream rates;
  rates << std::setprecision(4);
  if (o.split) {
    // what happened, not what the graph at t = 0 promised
    rates << "network split at t = " << o.split->at << " s: " << o.split->groups.size()
          << " groups at the end · the graph at t = 0 predicted: " << p.explanation;
  } else if (o.measured_rate && p.rate_discrete > 0 && std::isfinite(p.rate_discrete) && !o.times.empty()) {
    // the predicted decay from where the run started: d₀·e^(−rate·t), the slowest mode's envelope
    const double anchor = std::log10(std::max(o.initial_disagreement, kFloor));
    for (double tt : {t.lo, t.hi})
      predicted.push_back({tt, anchor - p.rate_discrete * (tt - o.times.front()) / std::log(10.0)});
    // the rate itself where there is room (the subtitle and summary.json give it too)
    legend.push_back({std::string(o.prediction_of.empty() ? "predicted" : "predicted for comparison") +
                          (width < kRoomyWidth ? "" : " d₀·e^(−" + tick_label(p.rate_discrete, 0.001) + " t)"),
                      colors::goal, LegendEntry::dashed});
    rates << "measured rate " << *o.measured_rate << " /s over t = " << o.fit_from << "–" << o.fit_to
          << " s · predicted " << p.rate_discrete << " /s (discrete; " << (components ? "the slowest component's k·λ₂ = " : "k·λ₂ = ")
          << p.rate_continuous << " /s)";
    if (!o.rate_comparable()) rates << "\nnot comparable: " << rate_not_comparable_because(o);
    if (!o.prediction_of.empty()) rates << "\npredicted for comparison: " << o.prediction_of << " did not drive the run";
  } else {
    rates << p.explanation;
  }
  axes.draw_line(list, measured, 2.2, robot_color(0));
  axes.draw_line(list, predicted, 2.2, colors::goal, Stroke::dashed);
  if (tolerance > 0) {
    const double ly = std::log10(tolerance);
    axes.draw_line(list, {{t.lo, ly}, {t.hi, ly}}, 1.2, colors::axis);
    legend.push_back({"tolerance " + tick_label(tolerance, tolerance / 10) + " m", colors::axis, LegendEntry::line});
  }
  axes.draw_frame(list, font(), "time t [s]",
                  components ? "max ‖p_i − its component's centroid‖ [m]" : "disagreement max ‖p_i − centroid‖ [m]");
  if (right > kRight)
    axes.draw_legend_outside(list, font(), legend);
  else
    axes.draw_legend(list, font(), legend);
  draw_title(list, font(), width, "Disagreement over time", describe_run(world) + "\n" + rates.str());
  return fig;
}

Figure disagreement_figure(const World& world, const ConsensusOutcome& o, int width, int height) {
  return with_legend_beside(width, [&](double right) { return disagreement_figure(world, o, width, height, right); });
}

std::vector<Figure> all_figures(const World& world, const Record& r, const RunResult& result, int width, int height,
                                bool unwrap_angles) {
  std::vector<Figure> figures;
  figures.push_back(trajectories_figure(world, r, width, height, &result));
  figures.push_back(positions_figure(world, r, width, height));
  figures.push_back(velocities_figure(world, r, width, height, unwrap_angles));
  if (const auto* spec = potential_field(world)) figures.push_back(field_figure(world, *spec, r, width, height));
  if (result.consensus) figures.push_back(disagreement_figure(world, *result.consensus, width, height));
  if (result.flocking && world.network && world.network->type == NetworkSpec::Type::radius)
    figures.push_back(components_figure(world, *result.flocking, width, height));
  if (result.flocking && result.flocking->lattice && !result.flocking->lattice->times.empty())
    figures.push_back(lattice_figure(world, *result.flocking->lattice, width, height));
  if (!result.metrics.empty()) figures.push_back(metrics_figure(world, result.metrics, width, height));
  return figures;
}

std::vector<std::filesystem::path> write_figures(const std::vector<Figure>& figures,
                                                 const std::filesystem::path& folder, Canvas& canvas, CancelFlag cancel,
                                                 bool svg, double dpi, bool pdf) {
  std::vector<std::filesystem::path> written;
  Image image;
  image.dpi = dpi;
  for (const Figure& f : figures) {
    cancel.check();
    cancel.progress("figures", written.size() / (1 + svg + pdf), figures.size());
    canvas.render(f.list, colors::background, image);
    write_png(folder / f.file, image, PngCompression::small);
    written.push_back(folder / f.file);
    if (svg) {
      const auto file = (folder / f.file).replace_extension(".svg");
      write_file_atomically(file, svg_document(f.list, canvas.width(), canvas.height(), colors::background));
      written.push_back(file);
    }
    if (pdf) {
      const auto file = (folder / f.file).replace_extension(".pdf");
      write_file_atomically(file, pdf_document(f.list, canvas.width(), canvas.height(), colors::background, dpi));
      written.push_back(file);
    }
  }
  cancel.progress("figures", figures.size(), figures.size());
  return written;
}

}  // namespace swarmbox
