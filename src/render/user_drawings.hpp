#pragma once
// A world's own shapes (`draw:`) on trajectories.png and the frames.
#include <functional>
#include <vector>

#include "swarmbox/render/draw_list.hpp"
#include "swarmbox/render/plot.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Draws every shape through `to_pixel` (world metres to pixels); the network's edges only when
/// `final_positions` are given.
void draw_user_shapes(DrawList& list, const World& world, const std::function<Vec2(Vec2)>& to_pixel,
                      const std::vector<Vec2>* final_positions = nullptr);

/// A legend entry for each labelled shape (and the network, when it is drawn).
void add_user_shapes_to_legend(std::vector<LegendEntry>& legend, const World& world, bool with_network);

/// Widens the ranges to hold every shape.
void include_user_shapes(const World& world, Range& x, Range& y);

}  // namespace swarmbox
