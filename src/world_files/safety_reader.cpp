#include "safety_reader.hpp"

#include <cmath>
#include <sstream>

namespace swarmbox {
namespace {

// [lo, hi] with lo < hi
std::pair<double, double> read_interval(const YamlSource& src, const YAML::Node& node, const std::string& path) {
  if (!node.IsSequence() || node.size() != 2)
    src.fail(node, path, "must be [min, max], two numbers");
  const double lo = read_finite(src, node[0], index_path(path, 0));
  const double hi = read_finite(src, node[1], index_path(path, 1));
  if (!(lo < hi)) src.fail(node, path, "min must be below max, got [" + node[0].Scalar() + ", " + node[1].Scalar() + "]");
  return {lo, hi};
}

double read_positive(MapReader& m, const std::string& key, double fallback, bool allow_infinity = false) {
  const YAML::Node node = m.optional(key);
  if (!node.IsDefined()) return fallback;
  const double v = read_finite(m.source(), node, m.path_of(key), allow_infinity);
  if (!(v > 0.0)) m.source().fail(node, m.path_of(key), "must be > 0, got " + node.Scalar());
  return v;
}

std::string robot_group_path(const Robot& r) {
  return index_path("robots", static_cast<std::size_t>(r.group));
}

}  // namespace

std::optional<ArenaSpec> read_arena(const YamlSource& src, const YAML::Node& node, const World& world) {
  if (!node.IsDefined()) return std::nullopt;
  MapReader m(src, node, "arena");
  const auto [x0, x1] = read_interval(src, m.required("x"), "arena.x");
  const auto [y0, y1] = read_interval(src, m.required("y"), "arena.y");
  m.finish();
  const ArenaSpec arena{{x0, y0}, {x1, y1}};
  for (std::size_t i = 0; i < world.robots.size(); ++i) {
    const Robot& r = world.robots[i];
    const Vec2 p = r.init.position;
    if (p.x - r.radius >= x0 && p.x + r.radius <= x1 && p.y - r.radius >= y0 && p.y + r.radius <= y1) continue;
    std::ostringstream msg;
    msg << "robot " << i << " (" << robot_group_path(r) << ") starts at (" << p.x << ", " << p.y << ") with radius "
        << r.radius << ", not inside the arena [" << x0 << ", " << x1 << "] × [" << y0 << ", " << y1 << "]";
    src.fail(node, "arena", msg.str());
  }
  return arena;
}

std::optional<BarrierSpec> read_safety(const YamlSource& src, const YAML::Node& node, const World& world) {
  if (!node.IsDefined() || node.IsNull()) return std::nullopt;
  MapReader top(src, node, "safety");
  const YAML::Node barrier = top.required("barrier");
  top.finish();
  MapReader m(src, barrier, "safety.barrier");
  BarrierSpec b;
  b.gain = read_positive(m, "gain", b.gain);
  b.safety_radius = read_positive(m, "safety_radius", b.safety_radius);
  b.magnitude_limit = read_positive(m, "magnitude_limit", b.magnitude_limit, true);
  if (const YAML::Node boundary = m.optional("boundary"); boundary.IsDefined()) {
    b.boundary = read_bool(src, boundary, "safety.barrier.boundary");
    if (b.boundary && !world.arena)
      src.fail(boundary, "safety.barrier.boundary", "keeping robots inside needs an arena: add arena: {x: [min, max], y: [min, max]}");
  }
  b.sensing_radius = read_positive(m, "sensing_radius", 0.0, true);
  if (const YAML::Node on = m.optional("acts_on"); on.IsDefined()) {
    b.on_inputs = read_choice(src, on, "safety.barrier.acts_on", {"law", "inputs"}) == "inputs";
    if (!world.mapping)
      src.fail(on, "safety.barrier.acts_on", "without a controller.mapping the barrier acts on the robots' inputs already");
  }
  const bool at_laws_points = world.mapping && !b.on_inputs;
  if (const YAML::Node l = m.optional("projection_distance"); l.IsDefined()) {
    if (at_laws_points)
      src.fail(l, "safety.barrier.projection_distance",
               "the barrier acts where the mapped law sees the robots (the mapping's l); `acts_on: inputs` filters "
               "the unicycle inputs through a projection distance of its own");
    b.projection_distance = read_positive(m, "projection_distance", b.projection_distance);
  }
  if (at_laws_points) b.projection_distance = world.mapping->offset();
  m.finish();
  for (const Robot& r : world.robots) {
    if (r.model == Model::single_integrator || is_kinematic_unicycle(r.model)) continue;
    src.fail(barrier, "safety.barrier",
             std::string("a barrier certificate filters velocity inputs: single_integrator, unicycle_kinematic and "
                         "differential_drive robots, not ") +
                 to_string(r.model) + " (" + robot_group_path(r) + ")");
  }
  return b;
}

std::optional<SensingSpec> read_sensing(const YamlSource& src, const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return std::nullopt;
  MapReader m(src, node, "sensing");
  SensingSpec s;
  for (auto [key, value] : {std::pair{"position_noise", &s.position_noise}, std::pair{"velocity_noise", &s.velocity_noise}}) {
    const YAML::Node v = m.optional(key);
    if (!v.IsDefined()) continue;
    *value = read_finite(src, v, m.path_of(key));
    if (*value < 0.0) src.fail(v, m.path_of(key), "must be ≥ 0 (a standard deviation), got " + v.Scalar());
  }
  m.finish();
  return s;
}

std::optional<SiToUnicycleMapping> read_mapping(const YamlSource& src, const YAML::Node& controller,
                                                const World& world) {
  if (!controller.IsDefined() || !controller.IsMap() || !controller["mapping"].IsDefined()) return std::nullopt;
  const YAML::Node node = controller["mapping"];
  MapReader top(src, node, "controller.mapping");
  SiToUnicycleMapping mapping;
  const YAML::Node projection = top.optional("si_to_unicycle"), heading = top.optional("si_to_unicycle_heading");
  if (projection.IsDefined() == heading.IsDefined())
    src.fail(node, "controller.mapping", "give one of si_to_unicycle: {projection_distance} or si_to_unicycle_heading: {linear_velocity_gain, angular_velocity_limit}");
  top.finish();
  if (projection.IsDefined() && !projection.IsNull()) {
    MapReader m(src, projection, "controller.mapping.si_to_unicycle");
    mapping.projection_distance = read_positive(m, "projection_distance", mapping.projection_distance);
    m.finish();
  }
  if (heading.IsDefined()) {
    mapping.kind = SiToUnicycleMapping::Kind::heading;
    if (!heading.IsNull()) {
      MapReader m(src, heading, "controller.mapping.si_to_unicycle_heading");
      mapping.linear_velocity_gain = read_positive(m, "linear_velocity_gain", mapping.linear_velocity_gain);
      mapping.angular_velocity_limit = read_positive(m, "angular_velocity_limit", mapping.angular_velocity_limit);
      m.finish();
    }
  }
  for (const Robot& r : world.robots) {
    if (is_kinematic_unicycle(r.model)) continue;
    src.fail(node, "controller.mapping",
             std::string("si_to_unicycle drives unicycle_kinematic and differential_drive robots, not ") +
                 to_string(r.model) + " (" + robot_group_path(r) + ")");
  }
  return mapping;
}

}  // namespace swarmbox
