#pragma once
// `expect:`: a world's checks on its run (expectation.hpp), each validated against the world.
#include <optional>

#include "swarmbox/world.hpp"
#include "yaml_reader.hpp"

namespace swarmbox {

/// `expect: [check, ...]` or `expect: {seeds: FIRST:LAST, checks: [...]}`; unset when absent.
/// Read after the rest of the world: a check that cannot apply to it (reach_goal without a goal,
/// flock without a network) is refused at its key.
std::optional<ExpectSpec> read_expect(const YamlSource& src, const YAML::Node& node, const World& world);

}  // namespace swarmbox
