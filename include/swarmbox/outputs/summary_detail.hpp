#pragma once
// What summary.json leaves to files of their own, so that it stays a few kilobytes whatever N:
// each robot's initial and final state (and its navigation outcome) are in robots.csv at any N, and
// summary.json lists them too only up to kSummaryDetailLimit robots; past kSummaryDetailLimit
// contact pairs, every pair goes to contacts.csv and summary.json keeps the kSummaryListed closest.
#include <cstddef>
#include <string>
#include <vector>

#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

inline constexpr std::size_t kSummaryDetailLimit = 1000;
/// How many entries a capped list of summary.json keeps (closest pairs, eigenvalues, stalled robots).
inline constexpr std::size_t kSummaryListed = 100;

inline constexpr const char* kRobotsFile = "robots.csv";
inline constexpr const char* kContactsFile = "contacts.csv";

bool robots_in_own_file(const World& world);
bool pairs_in_own_file(const CollisionReport& collisions);

/// robots.csv: robot,model,radius, the initial and final x,y,theta,v,vx,vy, and for navigation
/// final_distance,reached,time_reached,at_equilibrium,blocked,final_gradient_norm,final_speed.
std::string robots_csv(const World& world, const RunResult& result);

/// contacts.csv: kind,a,b,episodes,first_time,steps_in_contact,min_clearance (a: robot; b: the
/// other robot or the obstacle), in order of first contact.
std::string contacts_csv(const World& world, const CollisionReport& collisions);

/// The indices of report.pairs summary.json lists: all, or the kSummaryListed closest.
std::vector<std::size_t> listed_pairs(const CollisionReport& collisions);

/// The files beside summary.json that this run needs, as (name, content).
std::vector<std::pair<std::string, std::string>> summary_detail_files(const World& world, const RunResult& result);

}  // namespace swarmbox
