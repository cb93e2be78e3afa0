#pragma once
// The marks shared by figures and frames: robots (a heading triangle for unicycles, like the lab's
// draw_robot; a disc for integrators), obstacles at true size, point obstacles, the goal.
#include "swarmbox/render/draw_list.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// A robot at pixel p, `size` pixels in radius, heading `theta` (world radians, y up); hollow for
/// initial states, filled for current or final ones.
void draw_robot(DrawList& list, Model model, Vec2 p, double size, double theta, Color color, bool filled);

/// An obstacle of `radius` pixels at p; a point obstacle (radius 0 in the world) is a cross.
void draw_obstacle(DrawList& list, Vec2 p, double radius, bool point);

/// The world's walls (the arena's sides), each from pixel a to pixel b.
void draw_wall(DrawList& list, Vec2 a, Vec2 b);

/// One robot's own goal (go_to_goal, go_to_pose): a small cross.
void draw_robot_goal(DrawList& list, Vec2 p);

/// The goal: a ring with a cross.
void draw_goal(DrawList& list, Vec2 p);

/// A predicted consensus point: a diamond.
void draw_meeting_point(DrawList& list, Vec2 p);

/// A robot's size on screen: its body radius, but never smaller than can be seen.
double robot_glyph_size(double radius_px);

}  // namespace swarmbox
