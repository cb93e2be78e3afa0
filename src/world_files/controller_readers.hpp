#pragma once
// The built-in controllers' blocks of a world file: `controller: {type: potential_field |
// consensus | flocking, ...}`, each key checked and located like every other.
#include "swarmbox/world.hpp"
#include "yaml_reader.hpp"

namespace swarmbox {

/// An optional gain: ≥ 0 (or > 0 when zero is not allowed), `fallback` when absent.
double read_gain(MapReader& m, const std::string& key, double fallback, bool allow_zero = true);

/// kind, n and influence of the navigation's repulsive family, read from a mapping that may hold
/// other keys too.
RepulsiveSpec read_repulsive_fields(MapReader& m);
/// The same as a mapping of its own (absent: power, n = 1).
RepulsiveSpec read_repulsive(const YamlSource& src, const YAML::Node& node, const std::string& path);

PotentialFieldSpec read_potential_field(MapReader& m);
ConsensusSpec read_consensus(MapReader& m);
/// Reynolds' law or Olfati-Saber's (`law`), with their keys.
FlockingSpec read_flocking(MapReader& m);
/// `goal: [x, y]` for every robot or `goals:` one per robot (any form a position takes).
GoToGoalSpec read_go_to_goal(MapReader& m, std::size_t robot_count, std::uint64_t seed);
/// `distances:` one number for every pair or an N×N matrix, `gain`, `speed_limit`, `tolerance`.
FormationSpec read_formation(MapReader& m, std::size_t robot_count);
/// `distances`: one for every pair, or an N×N matrix (row-major d_ij ≥ 0) [m]
std::vector<double> read_formation_distances(const YamlSource& src, const YAML::Node& distances,
                                             const std::string& path, std::size_t robot_count);
/// `poses: [[x, y, θ], ...]`, one per robot, and the law's gains.
GoToPoseSpec read_go_to_pose(MapReader& m, std::size_t robot_count);

}  // namespace swarmbox
