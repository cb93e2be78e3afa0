#pragma once
// One frame of the simulation as a picture: obstacles at true size, the goal, robots as their
// glyphs (heading triangles for unicycles, velocity arrows for double integrators), recent trails,
// robots in contact highlighted, a time label and a scale bar.
#include "swarmbox/render/draw_list.hpp"
#include "swarmbox/render/plot.hpp"
#include "swarmbox/render/splat_layer.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// The world region shown in a frame, with equal aspect ratio, centred.
class Viewport {
 public:
  Viewport(Range2 region, int width, int height, double margin_px = 16.0);
  Vec2 to_pixel(Vec2 world) const;
  double pixels_per_metre() const { return scale_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Vec2 origin_;  // world point at the frame's centre
  double scale_;
  int width_, height_;
};

struct SceneOptions {
  double trail_seconds = 3.0;  ///< length of the trails behind robots; 0: none
  bool time_label = true;
  bool title = true;  ///< the world's name, top right
  bool scale_bar = true;
};

/// Whether draw_scene draws trails for this many robots (it then needs the frames of the last
/// options.trail_seconds; beyond 2,000 robots it draws none).
bool scene_draws_trails(std::size_t robots, const SceneOptions& options = {});

/// Draws a frame as triangles for the canvas: `frames` ends with the frame shown, after the
/// earlier frames its trails go through (oldest first: those of the last options.trail_seconds,
/// or none).
void draw_scene(DrawList& list, const World& world, const std::vector<const FrameState*>& frames, const Viewport& view,
                const SceneOptions& options = {});

/// The same picture as shapes of a CPU layer (reset to the view's size; splat_layer.hpp), to be
/// rasterized over the background: what video frames do, hundreds of thousands of shapes costing
/// far less than the canvas's triangles.
void splat_scene(SplatLayer& layer, const World& world, const std::vector<const FrameState*>& frames,
                 const Viewport& view, const SceneOptions& options = {});

}  // namespace swarmbox
