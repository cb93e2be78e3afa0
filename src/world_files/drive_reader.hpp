#pragma once
// A `robots:` entry's drive keys: `preset: gritsbot`, `wheel_radius`, `axle_length`, `inputs`,
// `limits: {speed, turn_rate, wheel_speed}`, `wheel_saturation` (docs/worlds.md, "Robot models").
#include "swarmbox/world.hpp"
#include "yaml_reader.hpp"

namespace swarmbox {

/// Robotarium's GRITSbot (rps/robotarium_abc.py): its collision radius [m], COLLISION_DIAMETER / 2
/// (what _validate() counts robots too close by), centred COLLISION_OFFSET ahead of the axle.
constexpr double kGritsbotRadius = 0.135 / 2.0;

/// The drive of one group of `model` robots; keys a model does not take are refused.
DriveSpec read_drive(MapReader& m, Model model);

}  // namespace swarmbox
