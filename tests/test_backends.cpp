// The Box2D backend against the exact Euler backend: where nothing touches, they are the same model.
#include <doctest/doctest.h>

#include <cmath>

#include "support.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

TEST_CASE("box2d and euler agree within 1e-4 m over the whole run on the contact-free lab worlds") {
  for (const std::string& file : kContactFreeNavigationWorlds) {
    CAPTURE(file);
    StateLog euler_log, box2d_log;
    const RunResult euler = run_logged(lab_world(file, {parse_override("physics=euler")}), euler_log);
    const RunResult box2d = run_logged(lab_world(file, {parse_override("physics=box2d")}), box2d_log);
    REQUIRE(euler_log.states.size() == box2d_log.states.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < euler_log.states.size(); ++k) {
      const State &a = euler_log.states[k], &b = box2d_log.states[k];
      for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, norm(a.position(i) - b.position(i)));
    }
    CHECK(worst < 1e-4);
    // and both see no contact, Box2D included
    CHECK(euler.collisions.episodes == 0);
    CHECK(box2d.collisions.episodes == 0);
    REQUIRE(box2d.box2d.has_value());
    CHECK(box2d.box2d->begin_events == 0);
    CHECK_FALSE(euler.box2d.has_value());
  }
}

TEST_CASE("the euler backend reproduces the lab's discretization exactly") {
  // x(k+1) = x(k) + dt·f(x(k), u(k)) with the logged controls, replayed by hand
  StateLog log;
  const World world = lab_world("unicycle_point_obstacle.yaml", {parse_override("physics=euler")});
  run_logged(world, log);
  const double dt = world.time.dt;
  for (std::size_t k = 0; k + 1 < log.states.size(); k += 97) {
    const State &s = log.states[k], &next = log.states[k + 1];
    const Controls& u = log.controls[k];
    CHECK(next.x[0] == s.x[0] + dt * s.speed[0] * std::cos(s.heading[0]));
    CHECK(next.y[0] == s.y[0] + dt * s.speed[0] * std::sin(s.heading[0]));
    CHECK(next.speed[0] == s.speed[0] + dt * u.ux[0]);
    CHECK(next.heading[0] == s.heading[0] + dt * u.uy[0]);
  }
}

TEST_CASE("a body driven faster than half of Box2D's per-step cap raises a warning") {
  // u = −α(p − g) with α = 60 and dt = 0.05: 3 m per step at the start
  const World world = world_from_yaml(R"(name: fast
time: {dt: 0.05, duration: 0.5}
robots:
  - {model: single_integrator, position: [0, 0]}
controller: {type: potential_field, goal: [1, 0], alpha: 60, beta: 0}
)",
                                      "fast.yaml");
  const RunResult r = simulate(world);
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].find("Box2D's cap") != std::string::npos);
  CHECK(simulate(world_from_yaml(R"(name: slow
time: {dt: 0.01, duration: 0.5}
robots:
  - {model: single_integrator, position: [0, 0]}
controller: {type: potential_field, goal: [1, 0], beta: 0}
)",
                                 "slow.yaml"))
            .warnings.empty());
}
