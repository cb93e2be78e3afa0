#pragma once
// --plugin: shared libraries of the user's, loaded before the world, whose static initializers
// register controllers (swarmbox::register_controller) that the world may then name.
#include <string>
#include <vector>

namespace swarmbox::cli {

/// Loads each library once, for the rest of the process; throws std::invalid_argument naming the
/// library and the loader's reason when one cannot be loaded.
void load_plugins(const std::vector<std::string>& paths);

}  // namespace swarmbox::cli
