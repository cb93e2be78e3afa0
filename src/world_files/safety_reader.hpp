#pragma once
// `arena:`, `safety: {barrier: ...}` and `controller.mapping`: the keys of Robotarium-class
// worlds (docs/worlds.md, "Arena" and "Safety").
#include "swarmbox/world.hpp"
#include "yaml_reader.hpp"

namespace swarmbox {

/// `arena: {x: [x_min, x_max], y: [y_min, y_max]}`; every robot must start inside it, whole.
std::optional<ArenaSpec> read_arena(const YamlSource& src, const YAML::Node& node, const World& world);

/// `safety: {barrier: {gain, safety_radius, magnitude_limit, boundary, sensing_radius,
/// projection_distance}}`; the robots must take velocity inputs.
std::optional<BarrierSpec> read_safety(const YamlSource& src, const YAML::Node& node, const World& world);

/// `sensing: {position_noise: σ, velocity_noise: σ}`, each ≥ 0.
std::optional<SensingSpec> read_sensing(const YamlSource& src, const YAML::Node& node);

/// `controller.mapping: {si_to_unicycle: {projection_distance: l}}`; every robot must be a
/// kinematic unicycle or a differential drive.
std::optional<SiToUnicycleMapping> read_mapping(const YamlSource& src, const YAML::Node& controller,
                                                const World& world);

}  // namespace swarmbox
