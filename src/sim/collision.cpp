#include "swarmbox/sim/collision.hpp"

#include <algorithm>
#include <cmath>

#include "swarmbox/sim/drive.hpp"
#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {

std::uint64_t BodyPair::key() const {
  return (static_cast<std::uint64_t>(kind) << 62) | (static_cast<std::uint64_t>(a) << 32) | b;
}

BodyPair BodyPair::from_key(std::uint64_t key) {
  return {static_cast<PairKind>(key >> 62), static_cast<std::uint32_t>((key >> 32) & 0x3FFFFFFFu),
          static_cast<std::uint32_t>(key & 0xFFFFFFFFu)};
}

std::optional<double> CollisionReport::min_clearance() const {
  if (!closest_robot_obstacle.measured() && !closest_robot_robot.measured() && !closest_robot_wall.measured())
    return std::nullopt;
  return std::min({closest_robot_obstacle.clearance, closest_robot_robot.clearance, closest_robot_wall.clearance});
}

CollisionMonitor::CollisionMonitor(const World& world) : world_(world) {
  for (const Robot& r : world.robots) {
    radius_.push_back(r.radius);
    max_radius_ = std::max(max_radius_, r.radius);
  }
  obstacle_reach_ = std::max(5.0, 10.0 * max_radius_);
  if (!world.obstacles.empty()) near_obstacles_ = ObstacleGrid(world.obstacles, obstacle_reach_);
  walls_ = wall_segments(world);
}

namespace {

void approach(ClosestApproach& closest, BodyPair pair, double clearance, std::int64_t step) {
  if (clearance < closest.clearance) closest = {clearance, step, pair};
}

}  // namespace

namespace {

// the state with each robot at its collision circle's centre (footprint_offset)
const State& at_footprints(const World& world, const State& s, State& scratch) {
  if (!has_footprint_offsets(world)) return s;
  scratch = s;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec2 c = footprint_of(world, s, i);
    scratch.x[i] = c.x;
    scratch.y[i] = c.y;
  }
  return scratch;
}

}  // namespace

void CollisionMonitor::observe(const State& state, const WalkedContacts* walked) {
  const State& s = at_footprints(world_, state, footprints_);
  step_contacts_.clear();
  check_robot_obstacle(s);
  if (walked && walked->exact && s.size() >= 2)
    take_robot_robot(*walked, s.step);
  else
    check_robot_robot(s);
  check_robot_wall(s);

  // a pair touching now that did not touch at the last step starts an episode; one touching at
  // both steps is found by walking both sorted lists together and keeps its record's index (in a
  // crowd nearly every contact goes on from the step before, and a lookup each cost the most)
  parallel_sort(step_contacts_);  // keys are unique
  touching_.clear();
  std::size_t before = 0;
  for (const StepContact& c : step_contacts_) {
    while (before < touching_before_.size() && touching_before_[before].key < c.key) ++before;
    const bool going_on = before < touching_before_.size() && touching_before_[before].key == c.key;
    std::size_t index;
    if (going_on) {
      index = touching_before_[before].index;
    } else {
      auto [it, inserted] = pair_index_.try_emplace(c.key, report_.pairs.size());
      if (inserted) report_.pairs.push_back({BodyPair::from_key(c.key), 0, s.step, 0, c.clearance});
      index = it->second;
    }
    touching_.push_back({c.key, index});
    PairContacts& p = report_.pairs[index];
    ++p.steps_in_contact;
    p.min_clearance = std::min(p.min_clearance, c.clearance);
    if (going_on) continue;
    ++p.episodes;
    ++report_.episodes;
    ++(p.pair.kind == PairKind::robot_obstacle ? report_.robot_obstacle
       : p.pair.kind == PairKind::robot_robot  ? report_.robot_robot
                                               : report_.robot_wall);
    if (!report_.first_step) report_.first_step = s.step;
  }
  std::swap(touching_, touching_before_);
}

void CollisionMonitor::check_robot_obstacle(const State& s) {
  if (world_.obstacles.empty()) return;
  // clearance = ‖p − c‖ − R − r, over the obstacles the grid lists within the reach of each robot:
  // every contact is among them, and the closest pair too once it is within reach − r_max (a pair
  // not listed is farther than that)
  double step_closest = INFINITY;
  auto check = [&](std::size_t i, std::uint32_t j) {
    const Obstacle& o = world_.obstacles[j];
    const double clearance = norm(s.position(i) - o.center) - o.radius - radius_[i];
    const BodyPair pair{PairKind::robot_obstacle, static_cast<std::uint32_t>(i), j};
    approach(report_.closest_robot_obstacle, pair, clearance, s.step);
    step_closest = std::min(step_closest, clearance);
    if (clearance < 0.0) step_contacts_.push_back({pair.key(), clearance});
  };
  for (std::size_t i = 0; i < s.size(); ++i)
    near_obstacles_.for_each_near(s.position(i), [&](std::uint32_t j) { check(i, j); });
  // nobody near an obstacle: only every pair can tell the closest, and only when the run has not
  // come closer before
  const double exact_below = obstacle_reach_ - max_radius_;
  if (step_closest <= exact_below || report_.closest_robot_obstacle.clearance <= exact_below) return;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::uint32_t j = 0; j < world_.obstacles.size(); ++j) {
      const Obstacle& o = world_.obstacles[j];
      const double clearance = norm(s.position(i) - o.center) - o.radius - radius_[i];
      approach(report_.closest_robot_obstacle, {PairKind::robot_obstacle, static_cast<std::uint32_t>(i), j}, clearance,
               s.step);
    }
}

void CollisionMonitor::check_robot_wall(const State& s) {
  if (walls_.empty()) return;
  // clearance = the signed distance from the arena's side, inward, less the robot's radius: a
  // robot outside the arena is in contact however far it went
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::uint32_t w = 0; w < walls_.size(); ++w) {
      const double clearance = walls_[w].clearance_from(s.position(i)) - radius_[i];
      const BodyPair pair{PairKind::robot_wall, static_cast<std::uint32_t>(i), w};
      approach(report_.closest_robot_wall, pair, clearance, s.step);
      if (clearance < 0.0) step_contacts_.push_back({pair.key(), clearance});
    }
}

// Point robots that met (consensus): their clearance cannot go below 0, so once the run's closest
// approach is 0 a step can only tell whether some two still coincide — found by sorting, O(N log N),
// where the grid would put them all in one cell and try every pair.
bool CollisionMonitor::points_still_coincide(const State& s) {
  if (max_radius_ > 0.0 || step_closest_ != 0.0 || report_.closest_robot_robot.clearance > 0.0) return false;
  coincident_.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) coincident_[i] = {s.x[i], s.y[i]};
  std::sort(coincident_.begin(), coincident_.end());
  return std::adjacent_find(coincident_.begin(), coincident_.end()) != coincident_.end();
}

void CollisionMonitor::check_robot_robot(const State& s) {
  if (s.size() < 2) return;
  if (points_still_coincide(s)) return;  // step_closest_ stays 0; the record cannot change
  // Pairs closer than the cell size h are all found; any other pair is at least h − 2·r_max apart
  // surface to surface. So the closest found pair is exact once its clearance is ≤ h − 2·r_max;
  // otherwise h doubles. Starting from last step's closest approach, one pass is the rule.
  const double last = std::isfinite(step_closest_) ? std::max(0.0, step_closest_) : 0.0;
  double h = std::max({2.5 * max_radius_, 1.25 * (last + 2.0 * max_radius_), 1e-3});
  parts_.resize(s.size() >= kParallelFrom ? worker_threads() : 1);
  while (true) {
    grid_.build_within(s.x, s.y, h);
    for (PartResult& p : parts_) p.contacts.clear(), p.best = {};
    // only pairs closer than h: any other is at least h − 2·r_max apart surface to surface
    grid_.for_each_close_pair(h, parts_.size(),
                              [&](std::size_t part, std::uint32_t i, std::uint32_t j, double, double, double d2) {
                                PartResult& p = parts_[part];
                                // the radii in id order: the same bits however the pair was met
                                const std::uint32_t a = std::min(i, j), b = std::max(i, j);
                                const double clearance = std::sqrt(d2) - radius_[a] - radius_[b];
                                if (clearance > p.best.clearance && clearance >= 0.0) return;
                                if (clearance < 0.0) p.contacts.push_back({BodyPair{PairKind::robot_robot, a, b}.key(), clearance});
                                p.best.meet(clearance, d2, a, b);
                              });
    ClosestPair best;
    for (const PartResult& p : parts_) best.meet(p.best);
    if (best.clearance <= h - 2.0 * max_radius_) {
      for (const PartResult& p : parts_)
        step_contacts_.insert(step_contacts_.end(), p.contacts.begin(), p.contacts.end());
      step_closest_ = best.clearance;
      approach(report_.closest_robot_robot, {PairKind::robot_robot, best.a, best.b}, best.clearance, s.step);
      return;
    }
    h *= 2.0;
  }
}

void CollisionMonitor::take_robot_robot(const WalkedContacts& walked, std::int64_t step) {
  for (const WalkedContacts::Contact& c : walked.contacts)
    step_contacts_.push_back({BodyPair{PairKind::robot_robot, c.a, c.b}.key(), c.clearance});
  step_closest_ = walked.closest.clearance;
  approach(report_.closest_robot_robot, {PairKind::robot_robot, walked.closest.a, walked.closest.b},
           walked.closest.clearance, step);
}

std::vector<std::uint8_t> robots_in_contact(const World& world, const State& state) {
  State scratch;
  const State& s = at_footprints(world, state, scratch);
  std::vector<std::uint8_t> touching(s.size(), 0);
  double max_radius = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) max_radius = std::max(max_radius, world.robots[i].radius);
  if (!world.obstacles.empty()) {
    // a robot touching an obstacle has its centre within r_max of the perimeter
    const ObstacleGrid near(world.obstacles, std::max(max_radius, 1e-6));
    for (std::size_t i = 0; i < s.size(); ++i)
      near.for_each_near(s.position(i), [&](std::uint32_t j) {
        const Obstacle& o = world.obstacles[j];
        if (norm(s.position(i) - o.center) - o.radius - world.robots[i].radius < 0.0) touching[i] = 1;
      });
  }
  for (const WallSegment& w : wall_segments(world))
    for (std::size_t i = 0; i < s.size(); ++i)
      if (w.clearance_from(s.position(i)) - world.robots[i].radius < 0.0) touching[i] = 1;
  if (s.size() < 2) return touching;
  // every touching pair is closer than 2·r_max: one grid pass at that cell size finds them all
  SpatialGrid grid;
  grid.build(s.x, s.y, std::max(2.0 * max_radius, 1e-6));
  grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
    if (norm(s.position(i) - s.position(j)) - world.robots[i].radius - world.robots[j].radius < 0.0)
      touching[i] = touching[j] = 1;
  });
  return touching;
}

Box2DCrossCheck cross_check(const CollisionReport& geometry, const std::vector<BodyPair>& box2d_begins) {
  Box2DCrossCheck check;
  check.begin_events = static_cast<std::int64_t>(box2d_begins.size());
  std::vector<std::uint64_t> seen_box2d, seen_geometry;
  for (const BodyPair& p : box2d_begins) seen_box2d.push_back(p.key());
  for (const PairContacts& p : geometry.pairs) seen_geometry.push_back(p.pair.key());
  std::sort(seen_box2d.begin(), seen_box2d.end());
  seen_box2d.erase(std::unique(seen_box2d.begin(), seen_box2d.end()), seen_box2d.end());
  std::sort(seen_geometry.begin(), seen_geometry.end());
  std::vector<std::uint64_t> diff;
  std::set_difference(seen_box2d.begin(), seen_box2d.end(), seen_geometry.begin(), seen_geometry.end(),
                      std::back_inserter(diff));
  for (std::uint64_t k : diff) check.only_box2d.push_back(BodyPair::from_key(k));
  diff.clear();
  std::set_difference(seen_geometry.begin(), seen_geometry.end(), seen_box2d.begin(), seen_box2d.end(),
                      std::back_inserter(diff));
  for (std::uint64_t k : diff) check.only_geometry.push_back(BodyPair::from_key(k));
  return check;
}

}  // namespace swarmbox
