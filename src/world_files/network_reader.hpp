#pragma once
// The `network:` key: complete, a fixed graph (edges, an adjacency matrix, or a named family), or
// a radius network.
#include <yaml-cpp/yaml.h>

#include "swarmbox/world.hpp"
#include "yaml_reader.hpp"

namespace swarmbox {

/// Reads a network over `robots` robots; every bad graph is a located error.
NetworkSpec read_network(const YamlSource& src, const YAML::Node& node, std::size_t robots);

/// The adjacency of a named family over n robots (row-major): complete, cycle, path, star, empty.
/// Directed cycles and paths have each robot i hear robot i − 1 (a path's robot 0 leads); a directed
/// star has every robot hear robot 0.
std::vector<double> named_adjacency(const std::string& name, std::size_t n, bool directed);

}  // namespace swarmbox
