#pragma once
// --set KEY=VALUE: replaces one value of the YAML tree before the world is validated, so an
// override passes exactly the checks the file's own value would.
#include <yaml-cpp/yaml.h>

#include <string>

#include "swarmbox/world_files/world_loader.hpp"

namespace swarmbox {

/// Writes the override into root (creating missing mapping keys) and returns its normalized key
/// path, e.g. "robots[0].heading". Throws WorldError naming the --set on a bad path or value.
std::string apply_override(YAML::Node& root, const Override& override);

}  // namespace swarmbox
