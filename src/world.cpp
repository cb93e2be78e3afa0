#include "swarmbox/world.hpp"

#include <algorithm>
#include <sstream>

namespace swarmbox {

const char* to_string(Model model) {
  switch (model) {
    case Model::single_integrator:
      return "single_integrator";
    case Model::unicycle:
      return "unicycle";
    case Model::double_integrator:
      return "double_integrator";
    case Model::unicycle_kinematic:
      return "unicycle_kinematic";
    case Model::differential_drive:
      return "differential_drive";
  }
  return "?";
}

std::string controller_type(const ControllerSpec& spec) {
  struct Name {
    std::string operator()(const PotentialFieldSpec&) const { return "potential_field"; }
    std::string operator()(const ConsensusSpec&) const { return "consensus"; }
    std::string operator()(const FlockingSpec&) const { return "flocking"; }
    std::string operator()(const CustomControllerSpec& c) const { return c.type; }
    std::string operator()(const NoController&) const { return "none"; }
    std::string operator()(const GoToGoalSpec&) const { return "go_to_goal"; }
    std::string operator()(const GoToPoseSpec&) const { return "go_to_pose"; }
    std::string operator()(const FormationSpec&) const { return "formation"; }
  };
  return std::visit(Name{}, spec);
}

std::string robot_label(const World& world, std::size_t i) {
  const auto group = static_cast<std::size_t>(world.robots[i].group);
  if (group >= world.group_labels.size() || world.group_labels[group].empty()) return "robot " + std::to_string(i);
  // a group's robots are consecutive: find its first and count them
  std::size_t first = i, end = i + 1;
  while (first > 0 && world.robots[first - 1].group == world.robots[i].group) --first;
  while (end < world.robots.size() && world.robots[end].group == world.robots[i].group) ++end;
  const std::string& label = world.group_labels[group];
  return end - first == 1 ? label : label + " " + std::to_string(i - first + 1);
}

std::optional<Vec2> goal_of(const World& world) {
  if (const auto* field = std::get_if<PotentialFieldSpec>(&world.controller)) return field->goal;
  if (const auto* flock = std::get_if<FlockingSpec>(&world.controller); flock && flock->goal)
    return flock->goal->position;
  return std::nullopt;
}

std::vector<Vec2> robot_goals(const World& world) {
  if (const auto* g = std::get_if<GoToGoalSpec>(&world.controller); g && g->waypoints.empty()) return g->goals;
  if (const auto* p = std::get_if<GoToPoseSpec>(&world.controller)) return p->positions;
  return {};
}

std::optional<Vec2> goal_of(const World& world, std::size_t robot) {
  if (const auto* g = std::get_if<GoToGoalSpec>(&world.controller)) {
    if (!g->waypoints.empty()) return std::nullopt;
    return g->goals.at(robot);
  }
  if (const auto* p = std::get_if<GoToPoseSpec>(&world.controller)) return p->positions.at(robot);
  return goal_of(world);
}

const std::vector<double>* formation_targets(const World& world) {
  if (const auto* f = std::get_if<FormationSpec>(&world.controller)) return &f->distances;
  if (const auto* c = std::get_if<CustomControllerSpec>(&world.controller); c && !c->formation_distances.empty())
    return &c->formation_distances;
  return nullptr;
}

const char* to_string(AnalysisRequest::Kind kind) {
  switch (kind) {
    case AnalysisRequest::Kind::consensus:
      return "consensus";
    case AnalysisRequest::Kind::flocking:
      return "flocking";
    case AnalysisRequest::Kind::navigation:
      return "navigation";
    case AnalysisRequest::Kind::formation:
      return "formation";
    case AnalysisRequest::Kind::registered:
      return "registered";
  }
  return "?";
}

const char* to_string(Physics physics) {
  return physics == Physics::box2d ? "box2d" : "euler";
}

Vec2 WallSegment::closest_point(Vec2 p) const {
  const Vec2 d = to - from;
  const double t = std::clamp(dot(p - from, d) / dot(d, d), 0.0, 1.0);
  return from + t * d;
}

double WallSegment::clearance_from(Vec2 p) const {
  if (!one_sided) return norm(p - closest_point(p));
  const Vec2 d = to - from;
  return (d.x * (p.y - from.y) - d.y * (p.x - from.x)) / norm(d);
}

bool has_footprint_offsets(const World& world) {
  return std::any_of(world.drives.begin(), world.drives.end(), [](const DriveSpec& d) { return d.footprint_offset > 0.0; });
}

std::vector<WallSegment> wall_segments(const World& world) {
  std::vector<WallSegment> walls;
  if (world.arena) {
    const Vec2 a = world.arena->min, c = world.arena->max;
    walls = {{{a.x, a.y}, {c.x, a.y}, true}, {{c.x, a.y}, {c.x, c.y}, true}, {{c.x, c.y}, {a.x, c.y}, true},
             {{a.x, c.y}, {a.x, a.y}, true}};
  }
  walls.insert(walls.end(), world.walls.begin(), world.walls.end());
  return walls;
}

std::string wall_name(const World& world, std::size_t w) {
  static const char* sides[] = {"the arena's bottom wall", "the arena's right wall", "the arena's top wall",
                                "the arena's left wall"};
  if (world.arena && w < 4) return sides[w];
  return "wall " + std::to_string(world.arena ? w - 4 : w);
}

std::string imperfections_of(const World& world) {
  std::ostringstream out;
  const auto add = [&](const std::string& what) { out << (out.tellp() > 0 ? "; " : "") << what; };
  if (world.network && world.network->dropout > 0.0) {
    std::ostringstream t;
    t << "messages lost with p = " << world.network->dropout << " each step";
    add(t.str());
  }
  if (world.network && world.network->delay > 0) add("heard " + std::to_string(world.network->delay) + " steps late");
  if (world.sensing && world.sensing->position_noise > 0.0) {
    std::ostringstream t;
    t << "positions sensed with σ = " << world.sensing->position_noise << " m";
    add(t.str());
  }
  if (world.sensing && world.sensing->velocity_noise > 0.0) {
    std::ostringstream t;
    t << "velocities sensed with σ = " << world.sensing->velocity_noise << " m/s";
    add(t.str());
  }
  return out.str();
}

std::string driver_of(const World& world) {
  return world.driven_by.empty() ? controller_type(world.controller) : world.driven_by;
}

std::string unused_law_note(const World& world) {
  if (world.driven_by.empty() || std::holds_alternative<NoController>(world.controller)) return "";
  return "the world's " + controller_type(world.controller) + " law was not used";
}

}  // namespace swarmbox
