#pragma once
// The `robots:` list: groups of robots, each with a model, a radius, a count and initial
// conditions given explicitly or drawn from seeded distributions.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <vector>

#include "swarmbox/world.hpp"
#include "yaml_reader.hpp"

namespace swarmbox {

/// Expands every group into robots, drawing random initial conditions from `seed`; each group's
/// `label` (empty when it has none) goes into `labels`, its drive into `drives`.
std::vector<Robot> read_robot_groups(const YamlSource& src, const YAML::Node& node, std::uint64_t seed,
                                     std::vector<std::string>& labels, std::vector<DriveSpec>& drives);

/// `count` points in any form a position takes (a point shared by all, a list, a distribution,
/// a circle), for targets such as goals; random forms draw from their own stream of `seed`.
std::vector<Vec2> read_target_points(const YamlSource& src, const YAML::Node& node, const std::string& path,
                                     std::size_t count, std::uint64_t seed, std::uint64_t stream);

}  // namespace swarmbox
