// A world's own shapes (`draw:`): dashed over the paths of trajectories.png and in every frame,
// each listed in the legend under its label; `{network: final}` draws who hears whom at the end.
#include "user_drawings.hpp"

#include <cmath>

#include "swarmbox/render/color.hpp"

namespace swarmbox {
namespace {

// the k-th shape's colour: muted, apart from the robots'
Color drawing_color(std::size_t k) {
  static const Color palette[] = {{90, 90, 102, 255}, {140, 64, 140, 255}, {51, 115, 115, 255}, {153, 102, 38, 255}};
  return palette[k % std::size(palette)];
}

// a polyline in pixels, as dashes of `dash` px with gaps of `gap` px
void dashed(DrawList& list, const std::vector<Vec2>& points, double width, Color color, double dash = 9,
            double gap = 6) {
  for (const auto& piece : dash_pieces(points, dash, gap)) list.polyline(piece, width, color);
}

std::vector<Vec2> circle_points(Vec2 center, double radius) {
  std::vector<Vec2> out;
  constexpr int kSegments = 120;
  for (int s = 0; s <= kSegments; ++s) {
    const double a = 2 * M_PI * s / kSegments;
    out.push_back(center + radius * Vec2{std::cos(a), std::sin(a)});
  }
  return out;
}

// the network's edges at positions (x, y): complete up to a readable size, a fixed graph, or ρ
void draw_network(DrawList& list, const NetworkSpec& net, const std::vector<Vec2>& at,
                  const std::function<Vec2(Vec2)>& to_pixel, Color color) {
  constexpr std::size_t kPairsUpTo = 2000;  // robots whose pairs are checked for a radius network
  const std::size_t n = at.size();
  if (net.type == NetworkSpec::Type::graph) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = net.heard_begin[i]; k < net.heard_begin[i + 1]; ++k)
        if (net.directed || net.heard[k] > i) list.line(to_pixel(at[i]), to_pixel(at[net.heard[k]]), 1.4, color);
    return;
  }
  if (n > (net.type == NetworkSpec::Type::complete ? 30 : kPairsUpTo)) return;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const bool hears = net.type == NetworkSpec::Type::complete || norm(at[i] - at[j]) < net.rho;
      if (!hears || (!net.directed && j < i)) continue;
      list.line(to_pixel(at[i]), to_pixel(at[j]), 1.4, color);
    }
}

}  // namespace

void draw_user_shapes(DrawList& list, const World& world, const std::function<Vec2(Vec2)>& to_pixel,
                      const std::vector<Vec2>* final_positions) {
  for (std::size_t k = 0; k < world.draw.size(); ++k) {
    const DrawItem& item = world.draw[k];
    const Color color = drawing_color(k);
    std::vector<Vec2> px;
    switch (item.kind) {
      case DrawItem::Kind::points:
        for (Vec2 p : item.points) {
          const Vec2 q = to_pixel(p);
          list.line(q - Vec2{6, 6}, q + Vec2{6, 6}, 2.0, color);
          list.line(q - Vec2{6, -6}, q + Vec2{6, -6}, 2.0, color);
        }
        break;
      case DrawItem::Kind::polyline:
        for (Vec2 p : item.points) px.push_back(to_pixel(p));
        if (item.closed) px.push_back(px.front());
        dashed(list, px, 2.0, color);
        break;
      case DrawItem::Kind::circle:
        for (Vec2 p : circle_points(item.center, item.radius)) px.push_back(to_pixel(p));
        dashed(list, px, 2.0, color);
        break;
      case DrawItem::Kind::network:
        if (final_positions && world.network)
          draw_network(list, *world.network, *final_positions, to_pixel, with_alpha(color, 0.7));
        break;
    }
  }
}

void add_user_shapes_to_legend(std::vector<LegendEntry>& legend, const World& world, bool with_network) {
  for (std::size_t k = 0; k < world.draw.size(); ++k) {
    const DrawItem& item = world.draw[k];
    if (item.kind == DrawItem::Kind::network && !with_network) continue;
    const std::string label = !item.label.empty()                     ? item.label
                              : item.kind == DrawItem::Kind::network ? std::string("network at the end")
                                                                     : std::string();
    if (label.empty()) continue;
    legend.push_back({label, drawing_color(k),
                      item.kind == DrawItem::Kind::points    ? LegendEntry::cross
                      : item.kind == DrawItem::Kind::network ? LegendEntry::line
                                                             : LegendEntry::dashed});
  }
}

void include_user_shapes(const World& world, Range& x, Range& y) {
  for (const DrawItem& item : world.draw) {
    for (Vec2 p : item.points) x.include(p.x), y.include(p.y);
    if (item.kind == DrawItem::Kind::circle) {
      x.include(item.center.x - item.radius), x.include(item.center.x + item.radius);
      y.include(item.center.y - item.radius), y.include(item.center.y + item.radius);
    }
  }
}

}  // namespace swarmbox
