#pragma once
// One frame of the simulation as a picture: obstacles at true size, the goal, robots as their
// glyphs (heading triangles for unicycles, velocity arrows for double integrators), recent trails,
// robots in contact highlighted, a time label and a scale bar.
#include "swarmbox/render/draw_list.hpp"
#include "swarmbox/render/plot.hpp"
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

/// Draws frame `frame` of the record.
void draw_scene(DrawList& list, const World& world, const FrameRecord& record, std::size_t frame, const Viewport& view,
                const SceneOptions& options = {});

}  // namespace swarmbox
