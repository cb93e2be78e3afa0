#include "drive_reader.hpp"

#include <cmath>

namespace swarmbox {
namespace {

// Robotarium's GRITSbot, from rps/robotarium_abc.py (robotarium_python_simulator, 2026):
// WHEEL_RADIUS = 0.016 m, BASE_LENGTH = 0.11 m, MAX_WHEEL_VELOCITY = MAX_LINEAR_VELOCITY /
// WHEEL_RADIUS = 0.2 / 0.016 rad/s; _threshold() clips each wheel on its own, which also caps
// v at 0.2 m/s and ω at 2·0.2/0.11 rad/s; set_velocities() takes (v, ω).
DriveSpec gritsbot() {
  DriveSpec d;
  d.wheel_radius = 0.016;
  d.axle_length = 0.11;
  d.wheel_speed_limit = 0.2 / 0.016;
  d.wheel_saturation = DriveSpec::WheelSaturation::clip;
  d.wheel_inputs = false;
  d.footprint_offset = 0.025;  // COLLISION_OFFSET: _validate() measures robots' distance from here
  d.preset = "gritsbot";
  return d;
}

double read_positive(MapReader& m, const std::string& key, double fallback, bool allow_infinity) {
  const YAML::Node node = m.optional(key);
  if (!node.IsDefined()) return fallback;
  const double v = read_finite(m.source(), node, m.path_of(key), allow_infinity);
  if (!(v > 0.0)) m.source().fail(node, m.path_of(key), "must be > 0, got " + node.Scalar());
  return v;
}

}  // namespace

DriveSpec read_drive(MapReader& m, Model model) {
  const YamlSource& src = m.source();
  const bool kinematic = is_kinematic_unicycle(model);
  const bool wheels = model == Model::differential_drive;
  const std::string name = to_string(model);
  DriveSpec d;
  if (const YAML::Node preset = m.optional("preset"); preset.IsDefined()) {
    read_choice(src, preset, m.path_of("preset"), {"gritsbot"});
    if (!wheels) src.fail(preset, m.path_of("preset"), "the gritsbot preset is a differential_drive, not " + name);
    d = gritsbot();
  }
  if (!wheels) {
    for (const char* key : {"wheel_radius", "axle_length", "inputs", "wheel_saturation"})
      m.forbid(key, std::string("only differential_drive robots take '") + key + "' (this group is " + name + ")");
  } else {
    d.wheel_radius = read_positive(m, "wheel_radius", d.wheel_radius, false);
    d.axle_length = read_positive(m, "axle_length", d.axle_length, false);
    if (d.wheel_radius == 0.0) src.fail(m.node(), m.path_of("wheel_radius"), "a differential_drive needs wheel_radius [m] (or preset: gritsbot)");
    if (d.axle_length == 0.0) src.fail(m.node(), m.path_of("axle_length"), "a differential_drive needs axle_length [m] (or preset: gritsbot)");
    if (const YAML::Node inputs = m.optional("inputs"); inputs.IsDefined())
      d.wheel_inputs = read_choice(src, inputs, m.path_of("inputs"), {"wheel_speeds", "velocities"}) == "wheel_speeds";
    if (const YAML::Node sat = m.optional("wheel_saturation"); sat.IsDefined())
      d.wheel_saturation = read_choice(src, sat, m.path_of("wheel_saturation"), {"scale", "clip"}) == "scale"
                               ? DriveSpec::WheelSaturation::scale
                               : DriveSpec::WheelSaturation::clip;
  }
  if (kinematic) {
    if (const YAML::Node offset = m.optional("footprint_offset"); offset.IsDefined()) {
      d.footprint_offset = read_finite(src, offset, m.path_of("footprint_offset"));
      if (d.footprint_offset < 0.0)
        src.fail(offset, m.path_of("footprint_offset"), "must be ≥ 0 [m], got " + offset.Scalar());
    }
  } else {
    m.forbid("footprint_offset", "only unicycle_kinematic and differential_drive robots take 'footprint_offset' (this group is " + name + ")");
  }
  const YAML::Node limits = m.optional("limits");
  if (limits.IsDefined() && !kinematic)
    src.fail(limits, m.path_of("limits"),
             "only unicycle_kinematic and differential_drive robots take 'limits' (this group is " + name + ")");
  if (limits.IsDefined()) {
    MapReader l(src, limits, m.path_of("limits"));
    d.speed_limit = read_positive(l, "speed", d.speed_limit, true);
    d.turn_rate_limit = read_positive(l, "turn_rate", d.turn_rate_limit, true);
    if (!wheels)
      l.forbid("wheel_speed", "only differential_drive robots have wheels (this group is " + name + ")");
    else
      d.wheel_speed_limit = read_positive(l, "wheel_speed", d.wheel_speed_limit, true);
    l.finish();
  }
  return d;
}

}  // namespace swarmbox
