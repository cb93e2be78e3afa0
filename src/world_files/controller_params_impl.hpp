#pragma once
// What a ControllerParams holds: its own copy of the YAML block and of the source's locations, so
// a World (and every copy of it) can hand the keys to a factory long after the file was read.
#include <memory>
#include <string>

#include "swarmbox/controller_params.hpp"
#include "swarmbox/simulation.hpp"
#include "yaml_reader.hpp"

namespace swarmbox {

struct ControllerParams::Impl {
  Impl(YamlSource source_, const YAML::Node& node, std::string path_, std::string type_)
      : source(std::move(source_)), type(std::move(type_)), reader(source, node, std::move(path_)) {
    reader.optional("type");
    reader.optional("mapping");  // the world's (controller.mapping), not the law's
  }
  YamlSource source;
  std::string type;
  MapReader reader;  // reads through `source`, which lives beside it
};

/// The keys as written, as JSON: numbers, booleans, lists and mappings keep their types.
Json params_json(const ControllerParams& params);

/// The params of the `controller:` block at `node` (its `type` already read).
ControllerParams controller_params(const YamlSource& source, const YAML::Node& node, const std::string& path,
                                   const std::string& type);

}  // namespace swarmbox
