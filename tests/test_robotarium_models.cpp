// Robotarium-class robots: kinematic unicycles and differential drives with their limits, the
// single-integrator ↔ unicycle maps, go_to_goal, the arena's walls and the barrier certificate,
// each against its equations and each bad key refused at its line.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "support.hpp"
#include "swarmbox/control/barrier.hpp"
#include "swarmbox/control/unicycle_mapping.hpp"
#include "swarmbox/sim/drive.hpp"
#include "swarmbox/all.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

DriveSpec wheels(double r, double L) {
  DriveSpec d;
  d.wheel_radius = r;
  d.axle_length = L;
  return d;
}

// the brute-force optimum over the half-planes: the target if feasible, else the best of every
// projection onto one line and every vertex of two, among the feasible ones
std::optional<Vec2> brute_force(Vec2 target, const std::vector<HalfPlane>& planes) {
  const auto feasible = [&](Vec2 u) {
    for (const HalfPlane& h : planes)
      if (dot(h.a, u) > h.b + 1e-9) return false;
    return true;
  };
  std::vector<Vec2> candidates{target};
  for (const HalfPlane& h : planes) candidates.push_back(target - ((dot(h.a, target) - h.b) / dot(h.a, h.a)) * h.a);
  for (std::size_t i = 0; i < planes.size(); ++i)
    for (std::size_t j = i + 1; j < planes.size(); ++j) {
      const Vec2 a = planes[i].a, b = planes[j].a;
      const double det = a.x * b.y - a.y * b.x;
      if (std::abs(det) < 1e-12) continue;
      candidates.push_back({(planes[i].b * b.y - a.y * planes[j].b) / det, (a.x * planes[j].b - planes[i].b * b.x) / det});
    }
  std::optional<Vec2> best;
  for (Vec2 c : candidates)
    if (feasible(c) && (!best || norm(c - target) < norm(*best - target))) best = c;
  return best;
}

std::string swap_world(int n, double radius, const std::string& physics, bool boundary) {
  return "name: swap\ntime: {dt: 0.033, duration: 15}\nphysics: " + physics +
         "\narena: {x: [-1.6, 1.6], y: [-1.0, 1.0]}\n"
         "robots:\n  - model: single_integrator\n    radius: 0.005\n    count: " + std::to_string(n) +
         "\n    position: {circle: {center: [0, 0], radius: " + std::to_string(radius) + "}}\n"
         "controller:\n  type: go_to_goal\n  goals: {circle: {center: [0, 0], radius: " + std::to_string(radius) +
         ", phase: pi}}\n  speed_limit: 0.2\n"
         "safety:\n  barrier: {gain: 100, safety_radius: 0.03, magnitude_limit: 0.2, boundary: " +
         (boundary ? "true" : "false") + "}\n";
}

}  // namespace

TEST_CASE("a differential drive's wheels give v = r(ω_L + ω_R)/2 and ω = r(ω_R − ω_L)/L, and back") {
  const DriveSpec d = wheels(0.016, 0.11);
  const UnicycleVelocity vw = from_wheel_speeds(d, 3.0, 5.0);
  CHECK(vw.v == doctest::Approx(0.016 * 8.0 / 2.0));
  CHECK(vw.omega == doctest::Approx(0.016 * 2.0 / 0.11));
  const Vec2 back = to_wheel_speeds(d, vw);
  CHECK(back.x == doctest::Approx(3.0));
  CHECK(back.y == doctest::Approx(5.0));
}

TEST_CASE("wheel-speed saturation scales both wheels by one factor, or clips each as Robotarium does") {
  DriveSpec d = wheels(0.016, 0.11);
  d.wheel_inputs = false;
  d.wheel_speed_limit = 12.5;
  const Vec2 asked{0.3, 3.0};  // (v, ω): the right wheel far past 12.5 rad/s
  const Vec2 w = to_wheel_speeds(d, {asked.x, asked.y});
  const UnicycleVelocity scaled = drive_velocity(d, Model::differential_drive, asked);
  const Vec2 ws = to_wheel_speeds(d, scaled);
  CHECK(std::max(std::abs(ws.x), std::abs(ws.y)) == doctest::Approx(12.5));
  CHECK(ws.x / ws.y == doctest::Approx(w.x / w.y));  // the curvature ω/v is kept
  CHECK(scaled.omega / scaled.v == doctest::Approx(asked.y / asked.x));
  d.wheel_saturation = DriveSpec::WheelSaturation::clip;
  const Vec2 wc = to_wheel_speeds(d, drive_velocity(d, Model::differential_drive, asked));
  CHECK(wc.x == doctest::Approx(w.x));  // the slower wheel untouched
  CHECK(wc.y == doctest::Approx(12.5));
  // speed and turn-rate limits clip v and ω
  DriveSpec k;
  k.speed_limit = 0.1;
  k.turn_rate_limit = 1.0;
  const UnicycleVelocity c = drive_velocity(k, Model::unicycle_kinematic, {-0.5, 4.0});
  CHECK(c.v == -0.1);
  CHECK(c.omega == 1.0);
}

TEST_CASE("a kinematic unicycle moves with its commanded v at once (no lag) and wraps its heading") {
  const World w = world_from_yaml(
      "time: {dt: 0.1, duration: 1}\nphysics: euler\nrobots:\n  - model: unicycle_kinematic\n    position: [0, 0]\n"
      "    heading: 3.0\n",
      "t.yaml");
  Simulation sim(w);
  sim.step(Controls({0.5}, {2.0}));
  CHECK(sim.state().x[0] == doctest::Approx(0.1 * 0.5 * std::cos(3.0)).epsilon(1e-14));
  CHECK(sim.state().y[0] == doctest::Approx(0.1 * 0.5 * std::sin(3.0)).epsilon(1e-14));
  CHECK(sim.state().heading[0] == doctest::Approx(3.2 - 2.0 * M_PI));
}

TEST_CASE("the gritsbot preset carries Robotarium's numbers") {
  const World w = world_from_yaml(
      "time: {dt: 0.033, duration: 1}\nrobots:\n  - preset: gritsbot\n    position: [0, 0]\n", "t.yaml");
  REQUIRE(w.robots[0].model == Model::differential_drive);
  CHECK(w.robots[0].radius == 0.0675);  // COLLISION_DIAMETER / 2
  CHECK(drive_of(w, 0).footprint_offset == 0.025);  // COLLISION_OFFSET
  const DriveSpec& d = drive_of(w, 0);
  CHECK(d.wheel_radius == 0.016);
  CHECK(d.axle_length == 0.11);
  CHECK(d.wheel_speed_limit == doctest::Approx(12.5));
  CHECK(!d.wheel_inputs);
  // the wheel limit caps v at 0.2 m/s
  CHECK(drive_velocity(d, Model::differential_drive, {1.0, 0.0}).v == doctest::Approx(0.2));
}

TEST_CASE("si_to_unicycle and unicycle_to_si are inverse, and the projected point moves as asked") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> any(-2.0, 2.0);
  for (int k = 0; k < 100; ++k) {
    const double theta = any(rng), l = 0.05;
    const Vec2 u{any(rng), any(rng)};
    const Vec2 back = unicycle_to_si(theta, si_to_unicycle(theta, u, l), l);
    CHECK(norm(back - u) < 1e-12);
  }
  // one Euler step: the projected point moves by dt·u to first order
  const double dt = 1e-5, theta = 0.7, l = 0.05;
  const Vec2 p{1.0, 2.0}, u{0.3, -0.2};
  const UnicycleVelocity vw = si_to_unicycle(theta, u, l);
  const Vec2 p1 = p + dt * vw.v * Vec2{std::cos(theta), std::sin(theta)};
  const Vec2 moved = projected_point(p1, theta + dt * vw.omega, l) - projected_point(p, theta, l);
  CHECK(norm(moved - dt * u) < 1e-9);
}

TEST_CASE("the half-plane QP is exact: it agrees with brute force on random problems") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> any(-1.0, 1.0);
  int feasible = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<HalfPlane> planes;
    const int m = 1 + trial % 9;
    for (int k = 0; k < m; ++k) planes.push_back({{any(rng), any(rng)}, 0.5 * any(rng)});
    const Vec2 target{2.0 * any(rng), 2.0 * any(rng)};
    const auto exact = closest_in_half_planes(target, planes);
    const auto brute = brute_force(target, planes);
    CAPTURE(trial);
    REQUIRE(exact.has_value() == brute.has_value());
    if (!exact) continue;
    ++feasible;
    CHECK(norm(*exact - *brute) < 1e-7);
  }
  CHECK(feasible > 500);
}

TEST_CASE("the barrier keeps every pair of a 100-robot swap through the centre at least r apart") {
  for (const std::string physics : {"euler", "box2d"}) {
    CAPTURE(physics);
    const World w = world_from_yaml(swap_world(100, 0.9, physics, true), "t.yaml");
    Simulation sim(w);
    double closest = INFINITY;
    while (!sim.done()) {
      sim.step();
      const State& s = sim.state();
      for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = i + 1; j < s.size(); ++j) closest = std::min(closest, norm(s.position(i) - s.position(j)));
    }
    CHECK(closest >= 0.03 - 1e-3);
    const RunResult r = sim.result();
    REQUIRE(r.safety);
    CHECK(r.safety->steps_changed > 0);
    CHECK(r.safety->infeasible == 0);
    CHECK(r.collisions.episodes == 0);
  }
  // without the filter the same swap collides: the check can fail
  const World bare = world_from_yaml(swap_world(100, 0.9, "euler", true), "t.yaml", {{"safety", "null"}});
  CHECK(simulate(bare).collisions.robot_robot > 0);
}

TEST_CASE("with boundary: true the barrier keeps robots inside the arena, without it they leave") {
  const std::string yaml =
      "time: {dt: 0.05, duration: 8}\nphysics: euler\narena: {x: [-1, 1], y: [-1, 1]}\nrobots:\n"
      "  - model: single_integrator\n    radius: 0.05\n    count: 4\n    position: [[0, 0], [0.3, 0], [0, 0.3], [-0.3, -0.3]]\n"
      "controller: {type: go_to_goal, goal: [3, 2], speed_limit: 0.5}\n"
      "safety: {barrier: {gain: 100, safety_radius: 0.1, magnitude_limit: 0.5, boundary: true}}\n";
  const RunResult kept = simulate(world_from_yaml(yaml, "t.yaml"));
  for (std::size_t i = 0; i < kept.final.size(); ++i) {
    CHECK(kept.final.x[i] <= 1.0);
    CHECK(kept.final.y[i] <= 1.0);
  }
  CHECK(kept.collisions.robot_wall == 0);
  const RunResult left = simulate(world_from_yaml(yaml, "t.yaml", {{"safety.barrier.boundary", "false"}}));
  CHECK(left.collisions.robot_wall > 0);  // the walls are validated like obstacles (euler has no walls to stop them)
  const RunResult walled = simulate(world_from_yaml(yaml, "t.yaml", {{"safety", "null"}, {"physics", "box2d"}}));
  for (std::size_t i = 0; i < walled.final.size(); ++i) CHECK(walled.final.x[i] <= 1.0 + 1e-3);  // Box2D's walls hold
}

TEST_CASE("go_to_goal drives single integrators to their own goals at the clipped speed") {
  const World w = world_from_yaml(
      "time: {dt: 0.01, duration: 20}\nphysics: euler\nrobots:\n  - model: single_integrator\n    count: 2\n"
      "    position: [[0, 0], [1, 0]]\ncontroller: {type: go_to_goal, goals: [[2, 0], [1, 3]], gain: 2, speed_limit: 0.5}\n",
      "t.yaml");
  Simulation sim(w);
  sim.step();
  CHECK(sim.state().vx[0] == doctest::Approx(0.5));  // k‖g − p‖ = 4 > 0.5: clipped
  while (!sim.done()) sim.step();
  CHECK(norm(sim.state().position(0) - Vec2{2, 0}) < 1e-6);
  CHECK(norm(sim.state().position(1) - Vec2{1, 3}) < 1e-6);
}

TEST_CASE("Robotarium-class keys are refused at their line with the reason") {
  const std::string head = "time: {dt: 0.1, duration: 1}\nrobots:\n";
  CHECK(has(world_error_of(head + "  - model: differential_drive\n    position: [0, 0]\n").what(), "needs wheel_radius"));
  CHECK(has(world_error_of(head + "  - model: differential_drive\n    wheel_radius: -1\n    axle_length: 0.1\n    position: [0, 0]\n").what(),
            "t.yaml:4:19: robots[0].wheel_radius: must be > 0"));
  CHECK(has(world_error_of(head + "  - model: single_integrator\n    position: [0, 0]\n    limits: {speed: 1}\n").what(),
            "only unicycle_kinematic and differential_drive robots take 'limits'"));
  CHECK(has(world_error_of(head + "  - model: unicycle_kinematic\n    position: [0, 0]\n    limits: {wheel_speed: 1}\n").what(),
            "only differential_drive robots have wheels"));
  CHECK(has(world_error_of(head + "  - model: single_integrator\n    position: [3, 0]\narena: {x: [-1, 1], y: [-1, 1]}\n").what(),
            "not inside the arena"));
  CHECK(has(world_error_of(head + "  - model: single_integrator\n    position: [0, 0]\narena: {x: [1, -1], y: [-1, 1]}\n").what(),
            "arena.x: min must be below max"));
  CHECK(has(world_error_of(head + "  - model: single_integrator\n    position: [0, 0]\nsafety: {barrier: {safety_radius: -0.1}}\n").what(),
            "safety.barrier.safety_radius: must be > 0"));
  CHECK(has(world_error_of(head + "  - model: single_integrator\n    position: [0, 0]\nsafety: {barrier: {boundary: true}}\n").what(),
            "needs an arena"));
  CHECK(has(world_error_of(head + "  - model: double_integrator\n    position: [0, 0]\nsafety: {barrier: {}}\n").what(),
            "filters velocity inputs"));
  CHECK(has(world_error_of(head + "  - model: single_integrator\n    position: [0, 0]\n"
                                  "controller: {type: go_to_goal, goal: [1, 1], mapping: {si_to_unicycle: {}}}\n").what(),
            "si_to_unicycle drives unicycle_kinematic and differential_drive robots"));
  CHECK(has(world_error_of(head + "  - model: unicycle_kinematic\n    position: [0, 0]\n"
                                  "controller: {type: potential_field, goal: [1, 1]}\n").what(),
            "run it through controller.mapping"));
  CHECK(has(world_error_of(head + "  - model: single_integrator\n    count: 2\n    position: [[0, 0], [1, 0]]\n"
                                  "controller: {type: go_to_goal, goals: [[1, 1]]}\n").what(),
            "lists 1 points for count 2"));
}

TEST_CASE("a footprint ahead of the axle is where collisions are measured and where Box2D's body sits") {
  // two GRITSbots 0.16 m apart, axle to axle: facing each other their circles (0.025 m ahead,
  // radius 0.0675) overlap; facing away they do not
  const auto contacts = [](const std::string& headings, const std::string& physics) {
    const World w = world_from_yaml("time: {dt: 0.033, duration: 0.1}\nphysics: " + physics +
                                        "\nrobots:\n  - preset: gritsbot\n    count: 2\n    position: [[0, 0], [0.16, 0]]\n"
                                        "    heading: " + headings + "\n",
                                    "t.yaml");
    Simulation sim(w);
    while (!sim.done()) sim.step(Controls(2));
    return sim.result();
  };
  CHECK(contacts("[0, pi]", "euler").collisions.robot_robot == 1);
  CHECK(contacts("[pi, 0]", "euler").collisions.robot_robot == 0);
  // in Box2D the bodies sit at the circles: facing away nothing touches and nothing moves
  const RunResult apart = contacts("[pi, 0]", "box2d");
  CHECK(apart.collisions.robot_robot == 0);
  CHECK(apart.final.x[1] == doctest::Approx(0.16).epsilon(1e-6));
  // a turning robot's axle follows the model exactly: the body is moved to where the circle goes
  const World w = world_from_yaml(
      "time: {dt: 0.033, duration: 3}\nrobots:\n  - preset: gritsbot\n    position: [0, 0]\n", "t.yaml");
  Simulation box(w), euler(world_from_yaml(w.yaml, "t.yaml", {{"physics", "euler"}}));
  while (!box.done()) {
    box.step(Controls({0.1}, {1.0}));
    euler.step(Controls({0.1}, {1.0}));
  }
  CHECK(norm(box.state().position(0) - euler.state().position(0)) < 1e-5);
  CHECK(has(world_error_of("time: {dt: 0.1, duration: 1}\nrobots:\n  - model: single_integrator\n    position: [0, 0]\n"
                           "    footprint_offset: 0.1\n").what(),
            "only unicycle_kinematic and differential_drive robots take 'footprint_offset'"));
}

TEST_CASE("a group's own controller drives its robots, waypoints are gone round in turn") {
  const std::string yaml =
      "time: {dt: 0.05, duration: 40}\nphysics: euler\nrobots:\n"
      "  - label: leader\n    model: single_integrator\n    position: [[0, 0]]\n"
      "    controller: {type: go_to_goal, waypoints: [[1, 0], [1, 1], [0, 1]], speed_limit: 0.5, tolerance: 0.05}\n"
      "  - label: followers\n    model: single_integrator\n    count: 2\n    position: [[-1, 0], [-1, -1]]\n"
      "    controller: {type: go_to_goal, goals: [[3, 3], [4, 4]], gain: 2}\n";
  const World w = world_from_yaml(yaml, "t.yaml");
  REQUIRE(w.group_controllers.size() == 2);
  Simulation sim(w);
  std::vector<bool> visited(3, false);
  const Vec2 waypoints[] = {{1, 0}, {1, 1}, {0, 1}};
  while (!sim.done()) {
    sim.step();
    for (int k = 0; k < 3; ++k) visited[k] = visited[k] || norm(sim.state().position(0) - waypoints[k]) < 0.06;
  }
  CHECK(visited[0]);
  CHECK(visited[1]);
  CHECK(visited[2]);
  CHECK(norm(sim.state().position(1) - Vec2{3, 3}) < 1e-6);  // each follower to its own goal
  CHECK(norm(sim.state().position(2) - Vec2{4, 4}) < 1e-6);
  CHECK(has(world_error_of("time: {dt: 0.1, duration: 1}\nrobots:\n  - model: single_integrator\n    count: 2\n"
                           "    position: [[0, 0], [1, 0]]\n    controller: {type: go_to_goal, goals: [[1, 1]]}\n")
                .what(),
            "robots[0].controller.goals: lists 1 points for count 2"));
  CHECK(has(world_error_of("time: {dt: 0.1, duration: 1}\nrobots:\n  - model: single_integrator\n    position: [0, 0]\n"
                           "    controller: {type: go_to_goal, goal: [1, 1], mapping: {si_to_unicycle: {}}}\n")
                .what(),
            "the mapping is the world's"));
  CHECK(has(world_error_of("time: {dt: 0.1, duration: 1}\nrobots:\n  - model: single_integrator\n    position: [0, 0]\n"
                           "safety: {barrier: {acts_on: inputs}}\n")
                .what(),
            "safety.barrier.acts_on: without a controller.mapping"));
}

TEST_CASE("through a mapping, consensus and formation are measured at the points the law drives") {
  // before: worlds/robotarium/consensus.yaml measured the axles, 0.05 m behind the points the law
  // moves: a rate of 0.058/s against 0.269 predicted, the disagreement floored at 0.05 m
  const World w = load_world(world_path("robotarium/consensus.yaml"));
  const RunResult r = simulate(w);
  REQUIRE(r.consensus);
  const ConsensusOutcome& c = *r.consensus;
  CHECK(c.measured_ahead == 0.05);
  REQUIRE(c.measured_rate);
  CHECK(std::abs(*c.measured_rate / c.predicted.rate_discrete - 1.0) < 0.01);
  CHECK(c.final_disagreement < 1e-3);
  CHECK(c.time_to_consensus);
  // the initial disagreement is the points', not the axles': recomputed here from the start
  const State s0 = initial_state(w);
  State points = s0;
  for (std::size_t i = 0; i < s0.size(); ++i) {
    const Vec2 q = projected_point(s0.position(i), s0.heading[i], 0.05);
    points.x[i] = q.x, points.y[i] = q.y;
  }
  CHECK(c.initial_disagreement == doctest::Approx(disagreement(points, c.predicted.groups)).epsilon(1e-12));
  CHECK(has(consensus_verdict(c), "Measured at the points 0.05 m ahead of the axles"));

  // formation through a projection: its error is the points' too
  World f = load_world(world_path("robotarium/formation_control.yaml"),
                       {{"controller.mapping", "{si_to_unicycle: {projection_distance: 0.05}}"}});
  Simulation sim(f);
  while (!sim.done()) sim.step();
  const RunResult fr = sim.result();
  const auto formation = std::find_if(fr.analyses.begin(), fr.analyses.end(), [](const auto& a) { return a.first == "formation"; });
  REQUIRE(formation != fr.analyses.end());
  CHECK(formation->second["measured_ahead"] == 0.05);
  const State& end = sim.state();
  const FormationSpec& spec = *sim.analyses().formation;
  double worst = 0.0;
  const std::size_t n = end.size();
  const auto q = [&](std::size_t i) { return projected_point(end.position(i), end.heading[i], 0.05); };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && spec.distances[i * n + j] > 0.0)
        worst = std::max(worst, std::abs(norm(q(j) - q(i)) - spec.distances[i * n + j]));
  CHECK(formation->second["final_error"].get<double>() == doctest::Approx(worst).epsilon(1e-12));
}
