// Flocks among obstacles, towards a goal: obstacle repulsion against its potential, the obstacle
// grid against brute force, the goal feedback, and the obstacle world — no robot–obstacle contact
// with avoidance, in both backends, and contacts without it.
#include <doctest/doctest.h>

#include <random>

#include "support.hpp"
#include "swarmbox/control/flocking.hpp"
#include "swarmbox/control/potential.hpp"
#include "swarmbox/sim/obstacle_grid.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

// Σ_obstacles U_rep(d_obs(p)): the potential obstacle_repulsion is minus the gradient of
double obstacle_potential(const ObstacleAvoidanceSpec& avoid, const std::vector<Obstacle>& obstacles, Vec2 p) {
  double u = 0.0;
  for (const Obstacle& o : obstacles) u += repulsive_potential(avoid.potential, avoid.beta, obstacle_offset(p, o));
  return u;
}

std::vector<Obstacle> random_obstacles(std::mt19937_64& rng, int count, double extent) {
  std::uniform_real_distribution<double> at(0.0, extent), radius(0.0, 1.5);
  std::vector<Obstacle> obstacles;
  for (int j = 0; j < count; ++j) obstacles.push_back({{at(rng), at(rng)}, j % 5 == 0 ? 0.0 : radius(rng)});
  return obstacles;
}

}  // namespace

TEST_CASE("obstacle repulsion is minus the gradient of the obstacles' potential") {
  std::mt19937_64 rng(5);
  const std::vector<Obstacle> obstacles = random_obstacles(rng, 12, 20.0);
  for (const RepulsiveKind kind : {RepulsiveKind::power, RepulsiveKind::khatib}) {
    ObstacleAvoidanceSpec avoid;
    avoid.beta = 1.7;
    avoid.potential.kind = kind;
    if (kind == RepulsiveKind::khatib) avoid.potential.influence = 3.0;
    const ObstacleGrid grid(obstacles, 3.0);
    std::uniform_real_distribution<double> at(-2.0, 22.0);
    int checked = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec2 p{at(rng), at(rng)};
      double nearest = INFINITY;
      for (const Obstacle& o : obstacles) nearest = std::min(nearest, norm(p - o.center) - o.radius);
      if (nearest < 0.3) continue;  // inside or on the perimeter: the potential's pole
      const double h = 1e-6;
      const Vec2 numeric{-(obstacle_potential(avoid, obstacles, p + Vec2{h, 0}) -
                           obstacle_potential(avoid, obstacles, p - Vec2{h, 0})) /
                             (2 * h),
                         -(obstacle_potential(avoid, obstacles, p + Vec2{0, h}) -
                           obstacle_potential(avoid, obstacles, p - Vec2{0, h})) /
                             (2 * h)};
      const ObstacleGrid* near = kind == RepulsiveKind::khatib ? &grid : nullptr;
      const Vec2 f = obstacle_repulsion(avoid, obstacles, near, p);
      CHECK(norm(f - numeric) <= 1e-5 * std::max(1.0, norm(f)));
      checked += norm(f) > 0.0;
    }
    CHECK(checked > 100);
  }
}

TEST_CASE("the obstacle grid lists every obstacle whose perimeter is within reach") {
  std::mt19937_64 rng(8);
  for (const double reach : {0.5, 2.0, 40.0}) {
    CAPTURE(reach);
    const std::vector<Obstacle> obstacles = random_obstacles(rng, 300, 100.0);
    const ObstacleGrid grid(obstacles, reach);
    std::uniform_real_distribution<double> at(-10.0, 110.0);
    for (int k = 0; k < 2000; ++k) {
      const Vec2 p{at(rng), at(rng)};
      std::vector<std::uint32_t> listed;
      grid.for_each_near(p, [&](std::uint32_t j) { listed.push_back(j); });
      CHECK(std::is_sorted(listed.begin(), listed.end()));
      for (std::uint32_t j = 0; j < obstacles.size(); ++j) {
        const bool within = norm(p - obstacles[j].center) - obstacles[j].radius <= reach;
        if (within) CHECK(std::binary_search(listed.begin(), listed.end(), j));
      }
      CHECK(listed.size() <= obstacles.size());
    }
  }
}

TEST_CASE("the goal feedback brings a lone robot to rest at the goal without overshoot") {
  // c₂ defaults to 2√c₁: critically damped, p(t) → g monotonically
  const World world = world_from_yaml(R"(name: goal
time: {dt: 0.01, duration: 30}
physics: euler
robots:
  - {model: double_integrator, position: [0, 0], velocity: [0, 0]}
network: {type: complete}
controller: {type: flocking, alpha: 0, goal: {position: [10, 0], gain: 0.5}}
)");
  const auto& spec = std::get<FlockingSpec>(world.controller);
  CHECK(goal_damping(*spec.goal) == doctest::Approx(2.0 * std::sqrt(0.5)));
  StateLog log;
  const RunResult r = run_logged(world, log);
  double furthest = 0.0;
  for (const State& s : log.states) furthest = std::max(furthest, s.x[0]);
  CHECK(furthest <= 10.0);
  CHECK(r.final.x[0] == doctest::Approx(10.0).epsilon(1e-4));
  REQUIRE(r.flocking);
  CHECK(r.flocking->goal_distance.value() < 1e-3);
  CHECK(r.flocking->time_at_goal.has_value());
  CHECK_FALSE(r.flocking->predicted_velocity.has_value());  // a goal acts from outside: v̄ is not conserved
}

TEST_CASE("a flock crosses the obstacle field to its goal without touching an obstacle in both backends") {
  for (const char* physics : {"box2d", "euler"}) {
    CAPTURE(physics);
    const World world = lab_world("flocking_obstacles_reynolds.yaml", {{"physics", physics}});
    REQUIRE(world.robots.size() == 100);
    REQUIRE(world.obstacles.size() >= 15);
    const RunResult r = simulate(world);
    CHECK(r.collisions.robot_obstacle == 0);
    CHECK(r.collisions.closest_robot_obstacle.clearance > 0.0);
    REQUIRE(r.flocking);
    CHECK(*r.flocking->goal_distance < 2.0);
    CHECK(r.flocking->final_components == 1);
  }
}

TEST_CASE("without avoidance the same flock runs into the obstacles, and the collision check says so") {
  for (const char* physics : {"box2d", "euler"}) {
    CAPTURE(physics);
    const RunResult r =
        simulate(lab_world("flocking_obstacles_reynolds.yaml", {{"physics", physics}, {"controller.avoid", "null"}}));
    CHECK(r.collisions.robot_obstacle > 10);
    if (std::string(physics) == "box2d") CHECK(r.box2d->agrees());
  }
}
