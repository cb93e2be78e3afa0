// Collision validation: contacts found from geometry with the right pair and first time, Box2D
// keeping bodies apart and agreeing with geometry, and the grid search matching all pairs.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "support.hpp"
#include "swarmbox/sim/collision.hpp"
#include "swarmbox/sim/spatial_grid.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

// With β = 0, u = −α(p − g) and Euler give p(k) = g + (1 − α dt)^k (p(0) − g): a straight line. The
// first step whose clearance to the obstacle is ≤ 0, computed from that closed form.
std::int64_t first_contact_step(const World& w) {
  const auto& spec = std::get<PotentialFieldSpec>(w.controller);
  const Vec2 p0 = w.robots[0].init.position;
  const Obstacle& o = w.obstacles[0];
  for (std::int64_t k = 0; k <= w.time.steps; ++k) {
    const Vec2 p = spec.goal + std::pow(1.0 - spec.alpha * w.time.dt, static_cast<double>(k)) * (p0 - spec.goal);
    if (norm(p - o.center) - o.radius - w.robots[0].radius <= 0.0) return k;
  }
  return -1;
}

const char* kHeadOn = R"(name: two robots meet at the goal
time: {dt: 0.01, duration: 5}
robots:
  - {model: single_integrator, radius: 0.1, position: [[-1, 0], [1, 0.05]]}
controller: {type: potential_field, goal: [0, 0], beta: 0}
)";

}  // namespace

TEST_CASE("the colliding world reports the robot-obstacle contact at the predicted first time") {
  const World world = lab_world("collision_no_repulsion.yaml", {parse_override("physics=euler")});
  const std::int64_t k = first_contact_step(world);
  REQUIRE(k > 0);
  const RunResult r = simulate(world);
  CHECK(r.collisions.episodes == 1);
  CHECK(r.collisions.robot_obstacle == 1);
  CHECK(r.collisions.robot_robot == 0);
  REQUIRE(r.collisions.first_step.has_value());
  CHECK(*r.collisions.first_step == k);
  REQUIRE(r.collisions.pairs.size() == 1);
  CHECK(r.collisions.pairs[0].pair == BodyPair{PairKind::robot_obstacle, 0, 0});
  // without bodies nothing stops the robot: it passes right through the obstacle
  CHECK(*r.collisions.min_clearance() < -0.15);
}

TEST_CASE("box2d keeps the robot out of the obstacle and its contact events agree with geometry") {
  const World world = lab_world("collision_no_repulsion.yaml");
  REQUIRE(world.physics == Physics::box2d);
  const RunResult r = simulate(world);
  REQUIRE(r.collisions.first_step.has_value());
  CHECK(std::abs(*r.collisions.first_step - first_contact_step(world)) <= 1);
  CHECK(r.collisions.robot_obstacle >= 1);
  // the overlap stays within Box2D's contact slop (0.005 m) instead of passing through
  CHECK(*r.collisions.min_clearance() > -0.01);
  // it slides around the obstacle and still arrives
  CHECK(r.navigation->robots[0].reached);
  REQUIRE(r.box2d.has_value());
  CHECK(r.box2d->agrees());
  CHECK(r.box2d->begin_events == r.collisions.episodes);
}

TEST_CASE("robots that meet are reported as a robot-robot pair and box2d keeps them apart") {
  for (const char* physics : {"euler", "box2d"}) {
    CAPTURE(physics);
    const World world = world_from_yaml(kHeadOn, "head_on.yaml", {parse_override(std::string("physics=") + physics)});
    const RunResult r = simulate(world);
    CHECK(r.collisions.robot_robot >= 1);
    CHECK(r.collisions.robot_obstacle == 0);
    REQUIRE_FALSE(r.collisions.pairs.empty());
    CHECK(r.collisions.pairs[0].pair == BodyPair{PairKind::robot_robot, 0, 1});
    const double deepest = *r.collisions.min_clearance();
    if (std::string(physics) == "box2d") {
      CHECK(deepest > -0.01);
      CHECK(r.box2d->agrees());
    } else {
      CHECK(deepest < -0.15);  // both end at the goal, on top of each other
    }
  }
}

TEST_CASE("the lab's navigation worlds report no collision") {
  for (const std::string& file : kContactFreeNavigationWorlds) {
    CAPTURE(file);
    const RunResult r = simulate(lab_world(file));
    CHECK(r.collisions.episodes == 0);
    CHECK_FALSE(r.collisions.first_step.has_value());
    CHECK(*r.collisions.min_clearance() > 0.0);
  }
}

TEST_CASE("grid pair search finds exactly the close pairs an all-pairs check finds") {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 200 + 100 * static_cast<std::size_t>(trial);
    const double extent = 1.0 + trial;
    std::uniform_real_distribution<double> u(-extent, extent);
    std::vector<double> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = u(rng), y[i] = u(rng);
    x[0] = 1e6;  // a far outlier must not break the hashing
    const double cell = 0.05 + 0.01 * trial;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> brute, grid_pairs;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        if (std::hypot(x[i] - x[j], y[i] - y[j]) < cell) brute.emplace_back(i, j);
    SpatialGrid grid;
    grid.build(x, y, cell);
    grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
      if (std::hypot(x[i] - x[j], y[i] - y[j]) < cell) grid_pairs.emplace_back(std::min(i, j), std::max(i, j));
    });
    std::sort(grid_pairs.begin(), grid_pairs.end());
    CHECK(grid_pairs == brute);
  }
}

TEST_CASE("a swarm with a few far-flung robots keeps a dense grid: every close pair, whole stencils, even parts") {
  // robots flung off a crowd (the overlaps of uniform starts) grow the bounding box without bound:
  // the grid must cover the swarm's core densely and bin the stragglers at its border
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 64.0);
  std::vector<double> x, y;
  for (int i = 0; i < 4096; ++i) x.push_back(u(rng)), y.push_back(u(rng));
  // far away, two of them close to each other, one just outside the core
  for (const auto& [px, py] : std::vector<std::pair<double, double>>{
           {1e5, 0.0}, {1e5 + 0.3, 0.2}, {-3e4, 2e4}, {0.0, 5e4}, {-0.5, 30.0}, {5e7, -5e7}}) {
    x.push_back(px), y.push_back(py);
  }
  const std::size_t n = x.size();
  const double cell = 1.0;
  SpatialGrid grid;
  grid.build(x, y, cell);
  REQUIRE(grid.dense());  // (a hash, without the border: its box has ~1e15 cells)
  std::vector<std::vector<std::uint32_t>> close(n);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> brute, found;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      if (std::hypot(x[i] - x[j], y[i] - y[j]) < cell) brute.emplace_back(i, j), close[i].push_back(j), close[j].push_back(i);
  grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
    if (std::hypot(x[i] - x[j], y[i] - y[j]) < cell) found.emplace_back(std::min(i, j), std::max(i, j));
  });
  std::sort(found.begin(), found.end());
  CHECK(found == brute);
  CHECK(std::count(brute.begin(), brute.end(), std::pair<std::uint32_t, std::uint32_t>{4096, 4097}) == 1);
  // each point's stencil holds every point closer than a cell
  std::vector<std::uint32_t> slot_of(n);
  for (std::uint32_t a = 0; a < n; ++a) slot_of[grid.order()[a]] = a;
  std::size_t missing = 0;
  grid.for_each_stencil(2, [&](std::size_t, std::uint32_t a, const std::pair<std::uint32_t, std::uint32_t>* ranges,
                               int count) {
    for (const std::uint32_t j : close[grid.order()[a]]) {
      bool in = false;
      for (int r = 0; r < count; ++r) in = in || (ranges[r].first <= slot_of[j] && slot_of[j] < ranges[r].second);
      missing += !in;
    }
  });
  CHECK(missing == 0);
  // two parts of about half the points each (cut at a cell's start), where the swarm fills the
  // bottom of its box and a trail of robots the rest
  std::vector<double> tx(x.begin(), x.begin() + 4096), ty(y.begin(), y.begin() + 4096);
  for (int i = 0; i < 100; ++i) tx.push_back(u(rng)), ty.push_back(64.0 + 9.0 * i);
  grid.build(tx, ty, cell);
  REQUIRE(grid.dense());
  const auto [first, last] = grid.part_slots(0, 2);
  CHECK(first == 0);
  CHECK(last >= tx.size() / 2);
  CHECK(last <= tx.size() / 2 + 16);
}

TEST_CASE("the closest robot-robot approach is exact whatever the spacing") {
  std::mt19937_64 rng(7);
  for (double spread : {0.5, 5.0, 500.0}) {
    CAPTURE(spread);
    World world;
    world.time = {0.01, 0.01, 1};
    std::uniform_real_distribution<double> u(0.0, spread), ru(0.01, 0.1);
    State s(300);
    for (std::size_t i = 0; i < s.size(); ++i) {
      world.robots.push_back({Model::single_integrator, ru(rng), 0, {}});
      s.x[i] = u(rng);
      s.y[i] = u(rng);
    }
    double best = INFINITY;
    int touching = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::size_t j = i + 1; j < s.size(); ++j) {
        const double c = norm(s.position(i) - s.position(j)) - world.robots[i].radius - world.robots[j].radius;
        best = std::min(best, c);
        touching += c <= 0.0;
      }
    CollisionMonitor monitor(world);
    monitor.observe(s);
    CHECK(monitor.report().closest_robot_robot.clearance == best);
    CHECK(monitor.report().robot_robot == touching);
  }
}

TEST_CASE("point robots that meet: the first coincidence is the record, later steps say 0 or the true gap") {
  const World world = world_from_yaml(R"(
time: {dt: 0.1, duration: 1}
physics: euler
robots:
  - {model: single_integrator, radius: 0, position: [[0, 0], [1, 0], [3, 0], [7, 0]]}
)",
                                      "t.yaml");
  CollisionMonitor monitor(world);
  State s(4);
  auto at = [&](std::int64_t step, std::vector<double> x) {
    s.step = step;
    for (std::size_t i = 0; i < 4; ++i) s.x[i] = x[i], s.y[i] = 0.0;
    monitor.observe(s);
    return monitor.step_robot_clearance();
  };
  CHECK(at(0, {0, 1, 3, 7}) == 1.0);
  CHECK(at(1, {0, 0, 3, 7}) == 0.0);  // robots 0 and 1 meet: the record
  CHECK(at(2, {2, 2, 2, 2}) == 0.0);  // all of them: still 0, the record kept
  CHECK(at(3, {2, 2, 5, 9}) == 0.0);
  CHECK(at(4, {0, 0.5, 5, 9}) == 0.5);  // apart again: the true gap, not a stale 0
  CHECK(at(5, {1, 1, 5, 9}) == 0.0);
  const ClosestApproach& record = monitor.report().closest_robot_robot;
  CHECK(record.clearance == 0.0);
  CHECK(record.step == 1);
  CHECK(record.pair.a == 0);
  CHECK(record.pair.b == 1);
  CHECK(monitor.report().episodes == 0);  // point robots never touch
}

namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void check_same_record(const CollisionReport& a, const CollisionReport& b) {
  CHECK(a.episodes == b.episodes);
  CHECK(a.robot_robot == b.robot_robot);
  CHECK(a.first_step == b.first_step);
  REQUIRE(a.pairs.size() == b.pairs.size());
  for (std::size_t k = 0; k < a.pairs.size(); ++k) {
    CAPTURE(k);
    CHECK(a.pairs[k].pair == b.pairs[k].pair);
    CHECK(a.pairs[k].episodes == b.pairs[k].episodes);
    CHECK(a.pairs[k].first_step == b.pairs[k].first_step);
    CHECK(a.pairs[k].steps_in_contact == b.pairs[k].steps_in_contact);
    CHECK(same_bits(a.pairs[k].min_clearance, b.pairs[k].min_clearance));
  }
  CHECK(same_bits(a.closest_robot_robot.clearance, b.closest_robot_robot.clearance));
  CHECK(a.closest_robot_robot.step == b.closest_robot_robot.step);
  CHECK(a.closest_robot_robot.pair == b.closest_robot_robot.pair);
}

}  // namespace

TEST_CASE("a flock's contacts taken from the law's walk over the grid are the monitor's own, to the bit") {
  // uniform starts overlap (contacts from the first step), two radii, an exact lattice (every
  // closest pair tied with many others: the pair named must not depend on the search's order)
  const std::string flock = R"(name: walked contacts
seed: 9
time: {dt: 0.02, duration: 2}
robots:
  - {model: double_integrator, radius: 0.1, count: 250, position: {uniform: {min: [0, 0], max: [14, 14]}},
     velocity: {normal: {mean: [0.5, 0.2], std: 0.6}}}
  - {model: double_integrator, radius: 0.17, count: 150, position: {uniform: {min: [0, 0], max: [14, 14]}},
     velocity: {normal: {mean: [0.5, 0.2], std: 0.6}}}
network: {type: radius, rho: 1.7}
controller: {type: flocking, alpha: 0.5, beta: 0.05, gamma: 0.1, separation: {kind: power, n: 1}}
)";
  const std::string lattice = R"(name: walked contacts on a lattice
time: {dt: 0.02, duration: 1}
robots:
  - {model: double_integrator, radius: 0.3, count: 400, position: {lattice: {min: [0, 0], max: [9.5, 9.5]}}}
network: {type: radius, rho: 1.7}
controller: {type: flocking, alpha: 0.5, beta: 0.05, gamma: 0.1, separation: {kind: power, n: 1}}
)";
  // equal radii on uniform starts, on both workers: the lanes' nearest edge lets the walk pass over
  // most robots' contact checks
  const std::string equal = R"(name: walked contacts of equal robots
seed: 4
time: {dt: 0.02, duration: 1}
robots:
  - {model: double_integrator, radius: 0.1, count: 1600, position: {uniform: {min: [0, 0], max: [40, 40]}},
     velocity: {normal: {mean: [0.5, 0.2], std: 0.6}}}
network: {type: radius, rho: 1.7}
controller: {type: flocking, alpha: 0.5, beta: 0.05, gamma: 0.1, separation: {kind: power, n: 1}}
)";
  // and so small that none touch: the closest pair alone decides which robots are checked
  std::string apart = equal;
  apart.replace(apart.find("radius: 0.1"), 11, "radius: 0.002");
  for (const std::string& text : {flock, lattice, equal, apart})
    for (const char* physics : {"euler", "box2d"}) {
      CAPTURE(physics);
      const World world = world_from_yaml(text, "walked.yaml", {parse_override(std::string("physics=") + physics)});
      StateLog log;
      const RunResult walked = run_logged(world, log);
      REQUIRE((walked.collisions.robot_robot > 0) == (text != apart));  // the walk found the contacts there are
      CollisionMonitor own(world);  // a search of its own at each state the run went through
      REQUIRE(walked.flocking);
      REQUIRE(walked.flocking->separation.size() == log.states.size());  // every step sampled
      double largest = 0.0;
      for (const Robot& r : world.robots) largest = std::max(largest, r.radius);
      for (std::size_t k = 0; k < log.states.size(); ++k) {
        own.observe(log.states[k]);
        CAPTURE(k);  // each step's closest pair, not only the run's
        CHECK(same_bits(walked.flocking->separation[k], own.step_robot_clearance() + 2.0 * largest));
      }
      check_same_record(walked.collisions, own.report());
    }
}
