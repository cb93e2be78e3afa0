#pragma once
// `report:` — a world's block, or a whole report.yaml: title, authors, course, date, notes, lab.
#include <optional>

#include "swarmbox/world.hpp"
#include "yaml_reader.hpp"

namespace swarmbox {

/// The mapping at `node`; unset when the node is absent. Every key is located on error.
std::optional<ReportSpec> read_report(const YamlSource& src, const YAML::Node& node, const std::string& path);

}  // namespace swarmbox
