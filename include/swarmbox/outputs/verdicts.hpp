#pragma once
// What a run concludes, in sentences: the lines `swarmbox run` prints after a run and report.html
// shows, assembled in one place so the two never differ.
#include <string>
#include <vector>

#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// One sentence on collisions: "no collisions; minimum clearance 0.73 m" or the first contact.
std::string collision_verdict(const World& world, const RunResult& result);

/// The verdict lines, in the order `swarmbox run` prints them: collisions, a note when Box2D's
/// contact events disagree with geometry, each robot's navigation, consensus, flocking.
std::vector<std::string> run_verdicts(const World& world, const RunResult& result);

/// The warnings a run ends with: the consensus stability bound when dt passes it, then the run's
/// own (RunResult::warnings, the up-front start warnings among them).
std::vector<std::string> run_warnings(const World& world, const RunResult& result);

}  // namespace swarmbox
