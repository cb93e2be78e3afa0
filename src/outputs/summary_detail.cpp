#include "swarmbox/outputs/summary_detail.hpp"

#include <algorithm>
#include <numeric>

#include "swarmbox/outputs/trajectory_csv.hpp"
#include "swarmbox/outputs/world_json.hpp"
#include "swarmbox/run_result.hpp"

namespace swarmbox {

bool robots_in_own_file(const World& world) {
  return world.robots.size() > kSummaryDetailLimit;
}

bool pairs_in_own_file(const CollisionReport& collisions) {
  return collisions.pairs.size() > kSummaryDetailLimit;
}

namespace {

void append_state(std::string& out, const State& s, std::size_t i) {
  for (double v : {s.x[i], s.y[i], s.heading[i], s.speed[i], s.vx[i], s.vy[i]}) {
    out += ',';
    append_number(out, v);
  }
}

}  // namespace

std::string robots_csv(const World& world, const RunResult& r) {
  std::string out = "robot,model,radius,x0,y0,theta0,v0,vx0,vy0,x,y,theta,v,vx,vy";
  if (r.navigation)
    out += ",final_distance,reached,time_reached,at_equilibrium,blocked,final_gradient_norm,final_speed";
  out += '\n';
  for (std::size_t i = 0; i < world.robots.size(); ++i) {
    out += std::to_string(i) + ',' + to_string(world.robots[i].model) + ',';
    append_number(out, world.robots[i].radius);
    append_state(out, r.initial, i);
    append_state(out, r.final, i);
    if (r.navigation) {
      const RobotNavigation& n = r.navigation->robots[i];
      out += ',';
      append_number(out, n.final_distance);
      out += n.reached ? ",1," : ",0,";
      if (n.time_reached) append_number(out, *n.time_reached);  // empty: never
      out += n.at_equilibrium ? ",1" : ",0";
      out += n.blocked ? ",1," : ",0,";
      append_number(out, n.final_gradient_norm);
      out += ',';
      append_number(out, n.final_speed);
    }
    out += '\n';
  }
  return out;
}

std::string contacts_csv(const World& world, const CollisionReport& c) {
  std::string out = "kind,a,b,episodes,first_time,steps_in_contact,min_clearance\n";
  for (const PairContacts& p : c.pairs) {
    out += p.pair.kind == PairKind::robot_obstacle ? "robot_obstacle,"
           : p.pair.kind == PairKind::robot_robot  ? "robot_robot,"
                                                   : "robot_wall,";
    out += std::to_string(p.pair.a) + ',' + std::to_string(p.pair.b) + ',' + std::to_string(p.episodes) + ',';
    append_number(out, static_cast<double>(p.first_step) * world.time.dt);
    out += ',' + std::to_string(p.steps_in_contact) + ',';
    append_number(out, p.min_clearance);
    out += '\n';
  }
  return out;
}

std::vector<std::size_t> listed_pairs(const CollisionReport& c) {
  std::vector<std::size_t> index(c.pairs.size());
  std::iota(index.begin(), index.end(), 0);
  if (!pairs_in_own_file(c)) return index;
  // the closest first, ties in order of first contact; then back in order of first contact
  std::partial_sort(index.begin(), index.begin() + kSummaryListed, index.end(), [&](std::size_t a, std::size_t b) {
    return c.pairs[a].min_clearance != c.pairs[b].min_clearance ? c.pairs[a].min_clearance < c.pairs[b].min_clearance
                                                                : a < b;
  });
  index.resize(kSummaryListed);
  std::sort(index.begin(), index.end());
  return index;
}

std::vector<std::pair<std::string, std::string>> summary_detail_files(const World& world, const RunResult& r) {
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back(kRobotsFile, robots_csv(world, r));  // at any N: summary.json names it always
  if (pairs_in_own_file(r.collisions)) files.emplace_back(kContactsFile, contacts_csv(world, r.collisions));
  return files;
}

}  // namespace swarmbox
