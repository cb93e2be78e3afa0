#pragma once
// The `network:` key: complete, a fixed graph (edges, an adjacency matrix, or a named family), or
// a radius network.
#include <yaml-cpp/yaml.h>

#include "swarmbox/world.hpp"
#include "yaml_reader.hpp"

namespace swarmbox {

/// Reads a network over `robots` robots; every bad graph is a located error.
NetworkSpec read_network(const YamlSource& src, const YAML::Node& node, std::size_t robots);

}  // namespace swarmbox
