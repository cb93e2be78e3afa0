#include "swarmbox/render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "swarmbox/render/font.hpp"
#include "user_drawings.hpp"
#include "swarmbox/render/glyphs.hpp"
#include "swarmbox/render/splat_layer.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/sim/parallel.hpp"
#include "swarmbox/sim/spatial_grid.hpp"

namespace swarmbox {

Viewport::Viewport(Range2 region, int width, int height, double margin) : width_(width), height_(height) {
  const double w = std::max(region.x.hi - region.x.lo, 1e-9), h = std::max(region.y.hi - region.y.lo, 1e-9);
  scale_ = std::min((width - 2 * margin) / w, (height - 2 * margin) / h);
  origin_ = {0.5 * (region.x.lo + region.x.hi), 0.5 * (region.y.lo + region.y.hi)};
}

Vec2 Viewport::to_pixel(Vec2 p) const {
  return {0.5 * width_ + (p.x - origin_.x) * scale_, 0.5 * height_ - (p.y - origin_.y) * scale_};
}

namespace {

// trail segments drawn per frame, over all robots
constexpr std::size_t kTrailSegmentBudget = 4000;

// A scale bar about a sixth of the frame wide, at a round length.
void draw_scale_bar(DrawList& list, const Viewport& view) {
  const double target = view.width() / 6.0 / view.pixels_per_metre();
  const double magnitude = std::pow(10.0, std::floor(std::log10(target)));
  const double f = target / magnitude;
  const double length = (f < 2 ? 1 : f < 5 ? 2 : 5) * magnitude;
  const double px = length * view.pixels_per_metre();
  const Vec2 a{24, view.height() - 24.0}, b = a + Vec2{px, 0};
  list.line(a, b, 3, colors::axis);
  list.line(a - Vec2{0, 6}, a + Vec2{0, 1.5}, 2, colors::axis);
  list.line(b - Vec2{0, 6}, b + Vec2{0, 1.5}, 2, colors::axis);
  char text[32];
  std::snprintf(text, sizeof text, length >= 1 ? "%.0f m" : "%.3g m", length);
  Font::standard().draw(list, text, {0.5 * (a.x + b.x), a.y - 8}, 15, colors::text, Align::center, VAlign::bottom);
}

// edges shorter than this many pixels are not drawn (the glyphs cover them)
constexpr double kShortestEdge = 2.0;

// Big swarms: a glyph smaller than its usual 6 px once robots would fill the frame closer than
// that (0.3 of the spacing they would have spread over the whole frame), down to 1.5 px; beyond
// 2,000 robots no trails (fewer than two segments each fit the budget: texture, not curves).
double dense_glyph_limit(const Viewport& view, std::size_t robots) {
  const double spacing = std::sqrt(static_cast<double>(view.width()) * view.height() /
                                   static_cast<double>(std::max<std::size_t>(1, robots)));
  return std::clamp(0.3 * spacing, 1.5, 6.0);
}

// complete networks draw their N(N−1)/2 edges only while that stays readable
constexpr std::size_t kCompleteEdgesUpTo = 30;

// Where the swarm is drawn: the CPU layer when there is one, else the list's triangles.
struct Pen {
  DrawList& list;
  SplatLayer* layer;
  void line(Vec2 a, Vec2 b, double width, Color c) { layer ? layer->line(a, b, width, c) : list.line(a, b, width, c); }
  void arrow(Vec2 a, Vec2 b, double width, double head, Color c) {
    layer ? layer->arrow(a, b, width, head, c) : list.arrow(a, b, width, head, c);
  }
  void polyline(const std::vector<Vec2>& points, double width, Color c) {
    layer ? layer->polyline(points, width, c) : list.polyline(points, width, c);
  }
  void circle(Vec2 p, double radius, double width, Color c) {
    layer ? layer->circle(p, radius, width, c) : list.circle(p, radius, width, c);
  }
  // a filled robot glyph, as draw_robot draws it
  void robot(Model model, Vec2 p, double size, double theta, Color c) {
    if (!layer) return draw_robot(list, model, p, size, theta, c, true);
    if (has_heading(model))
      layer->oriented_triangle(p, 1.5 * size, -theta, c);
    else
      layer->disc(p, size, c);
  }
};

// How many workers record the swarm's shapes: with a CPU layer and a big swarm one per core (their
// pieces are joined in order, so the layer is one thread's), else one.
std::size_t shape_parts(const Pen& pen, std::size_t robots) {
  return pen.layer && robots >= kParallelFrom ? worker_threads() : 1;
}

// What part `part` of `parts` draws with: its piece of the layer when the shapes are split, else
// the pen itself (between the layer's begin_parts and end_parts when split).
Pen part_pen(Pen& pen, std::size_t part, std::size_t parts) {
  return parts > 1 ? Pen{pen.list, &pen.layer->piece(part)} : pen;
}

// Communication edges at this frame: who hears whom. Directed edges are arrows in the direction
// information flows, from the robot heard to the robot hearing it.
void draw_edges(Pen& pen, const World& world, const FrameState& r, const Viewport& view) {
  if (!world.network) return;
  const NetworkSpec& net = *world.network;
  const std::size_t n = r.x.size();
  auto at = [&](std::size_t i) { return view.to_pixel({r.x[i], r.y[i]}); };
  const Color edge = with_alpha(colors::axis, n > 200 ? 0.25 : 0.45);
  const double width = n > 200 ? 0.8 : 1.2;
  switch (net.type) {
    case NetworkSpec::Type::complete:
      if (n > kCompleteEdgesUpTo) return;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) pen.line(at(i), at(j), width, edge);
      return;
    case NetworkSpec::Type::graph:
      for (std::size_t i = 0; i < n; ++i)
        for (std::uint32_t k = net.heard_begin[i]; k < net.heard_begin[i + 1]; ++k) {
          const std::size_t j = net.heard[k];
          if (!net.directed) {
            if (j > i) pen.line(at(i), at(j), width, edge);
            continue;
          }
          // j → i, stopping short of the robot so the head shows
          const Vec2 from = at(j), to = at(i), d = to - from;
          const double length = norm(d);
          if (length > 24) pen.arrow(from, to - (12.0 / length) * d, width, 9, edge);
        }
      return;
    case NetworkSpec::Type::radius: {
      // an edge shorter than this lies under its robots' glyphs
      if (net.rho * view.pixels_per_metre() < kShortestEdge) return;
      // in the grid's cell order (the same order every time, whatever the number of parts, and
      // neighbouring edges drawn together), not sorted by robot
      // kept from frame to frame: a video's frames would otherwise touch fresh pages each time
      // (references: the workers below must see this thread's, not their own)
      struct Scratch {
        ScratchVector<double> x, y;
        SpatialGrid grid;
        ScratchVector<Vec2> pixel;
      };
      thread_local Scratch kept;
      ScratchVector<double>&x = kept.x, &y = kept.y;  // (not bindings: clang 14 cannot capture those)
      SpatialGrid& grid = kept.grid;
      ScratchVector<Vec2>& pixel = kept.pixel;
      x.assign(r.x.begin(), r.x.end());
      y.assign(r.y.begin(), r.y.end());
      grid.build(x, y, net.rho);
      // the robots' pixels in the grid's slot order (a pair's ends read in sequence, not by id)
      const auto sx = grid.sorted_x(), sy = grid.sorted_y();
      pixel.resize(sx.size());
      for (std::size_t a = 0; a < pixel.size(); ++a) pixel[a] = view.to_pixel({sx[a], sy[a]});
      const double within2 = net.rho * net.rho;
      const std::size_t parts = grid.part_count(shape_parts(pen, n));
      if (parts > 1) pen.layer->begin_parts(parts);
      grid.for_each_candidate_range(parts, [&](std::size_t part, std::uint32_t a, std::uint32_t first,
                                               std::uint32_t last) {
        Pen piece = part_pen(pen, part, parts);
        for (std::uint32_t b = first; b < last; ++b) {
          const double dx = sx[b] - sx[a], dy = sy[b] - sy[a];
          if (dx * dx + dy * dy >= within2) continue;
          if (squared_norm(pixel[b] - pixel[a]) >= kShortestEdge * kShortestEdge)
            piece.line(pixel[a], pixel[b], width, edge);
        }
      });
      if (parts > 1) pen.layer->end_parts();
      return;
    }
  }
}

}  // namespace

bool scene_draws_trails(std::size_t robots, const SceneOptions& options) {
  return options.trail_seconds > 0 && robots <= kTrailSegmentBudget / 2;
}

namespace {

// Robot i at this frame: its contact ring, its glyph and, for double integrators, its velocity.
void draw_robot_marks(Pen& pen, const World& world, const FrameState& now, const Viewport& view, std::size_t i,
                      double glyph_limit) {
  const std::size_t n = now.x.size();
  const double ppm = view.pixels_per_metre();
  const Robot& robot = world.robots[i];
  const Vec2 p = view.to_pixel({now.x[i], now.y[i]});
  const double size = std::min(robot_glyph_size(robot.radius * ppm), std::max(robot.radius * ppm, glyph_limit));
  if (now.in_contact[i]) pen.circle(p, size + 2.5, n > 200 ? 1.5 : 3.0, colors::collision);
  pen.robot(robot.model, p, size, now.heading[i], robot_color(i));
  if (robot.model == Model::double_integrator) {
    // the distance covered in one second, capped so fast robots do not cross the frame; in dense
    // swarms (glyphs shrunk) none that would hardly leave its glyph, and the others capped at four
    // glyph sizes, not across a dozen neighbours: a clutter of heads is unreadable
    Vec2 v{now.vx[i] * ppm, -now.vy[i] * ppm};
    const double length = norm(v), cap = glyph_limit >= 6 ? 60.0 : 4 * glyph_limit;
    if (length > cap) v = (cap / length) * v;
    if (length > 1 && (glyph_limit >= 6 || length > 2 * size + 2))
      pen.arrow(p, p + v, 1.5, 6, mix(robot_color(i), colors::black, 0.35));
  }
}

// The scene into `list`, or with a layer, into the layer: the obstacles, the goal and the labels
// go through `list` (a VectorDrawList then) and are replayed into the layer in their turn.
void scene(DrawList& list, SplatLayer* layer, const World& world, const std::vector<const FrameState*>& frames,
           const Viewport& view, const SceneOptions& options) {
  const FrameState& now = *frames.back();
  const double ppm = view.pixels_per_metre();
  for (const WallSegment& w : wall_segments(world)) draw_wall(list, view.to_pixel(w.from), view.to_pixel(w.to));
  for (const Obstacle& o : world.obstacles)
    draw_obstacle(list, view.to_pixel(o.center), o.radius * ppm, o.radius == 0.0);
  if (const auto goal = goal_of(world)) draw_goal(list, view.to_pixel(*goal));
  for (const Vec2& g : robot_goals(world)) draw_robot_goal(list, view.to_pixel(g));
  draw_user_shapes(list, world, [&](Vec2 p) { return view.to_pixel(p); });
  if (layer) {
    layer->draw(list, Font::standard());
    list.clear();
  }

  Pen pen{list, layer};
  draw_edges(pen, world, now, view);

  // trails: the positions at the frames of the last few seconds
  const std::size_t n = now.x.size();
  if (scene_draws_trails(n, options) && frames.size() > 1) {
    std::size_t first = frames.size() - 1;
    while (first > 0 && now.time - frames[first - 1]->time <= options.trail_seconds) --first;
    const std::size_t last = frames.size() - 1;
    // up to 40 points per trail, fewer for big swarms: thousands of trails read as texture more
    // than as curves
    const std::size_t points = std::clamp<std::size_t>(kTrailSegmentBudget / std::max<std::size_t>(1, n), 3, 40);
    const std::size_t stride = std::max<std::size_t>(1, (last - first) / points);
    std::vector<Vec2> trail;
    for (std::size_t i = 0; i < n; ++i) {
      trail.clear();
      for (std::size_t k = first; k < last; k += stride)
        trail.push_back(view.to_pixel({frames[k]->x[i], frames[k]->y[i]}));
      trail.push_back(view.to_pixel({now.x[i], now.y[i]}));
      // opaque and pale rather than translucent: overlapping joins would show as dots
      if (trail.size() > 1) pen.polyline(trail, n > 200 ? 1.0 : 2.0, mix(robot_color(i), colors::background, 0.55));
    }
  }

  const double glyph_limit = dense_glyph_limit(view, n);
  // consecutive robots per part: joined, the serial loop's order
  const std::size_t parts = shape_parts(pen, n);
  if (parts > 1) pen.layer->begin_parts(parts);
  run_chunks(parts, [&](std::size_t part) {
    Pen piece = part_pen(pen, part, parts);
    for (std::size_t i = n * part / parts; i < n * (part + 1) / parts; ++i)
      draw_robot_marks(piece, world, now, view, i, glyph_limit);
  });
  if (parts > 1) pen.layer->end_parts();
  if (options.time_label) {
    char text[48];
    std::snprintf(text, sizeof text, "t = %.2f s", now.time);
    Font::standard().draw(list, text, {18, 16}, 20, colors::text, Align::left, VAlign::top);
  }
  if (options.title)
    Font::standard().draw(list, world.name, {view.width() - 18.0, 16}, 15, with_alpha(colors::text, 0.8), Align::right,
                          VAlign::top);
  if (options.scale_bar) draw_scale_bar(list, view);
  if (layer) layer->draw(list, Font::standard());
}

}  // namespace

void draw_scene(DrawList& list, const World& world, const std::vector<const FrameState*>& frames, const Viewport& view,
                const SceneOptions& options) {
  scene(list, nullptr, world, frames, view, options);
}

void splat_scene(SplatLayer& layer, const World& world, const std::vector<const FrameState*>& frames,
                 const Viewport& view, const SceneOptions& options) {
  layer.reset(view.width(), view.height());
  VectorDrawList marks;
  scene(marks, &layer, world, frames, view, options);
}

}  // namespace swarmbox
