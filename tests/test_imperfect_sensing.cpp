// Imperfect sensing and communication, and walls: noise of the stated σ on what the controller
// sees (never on the true state), messages lost at the stated rate, states heard k steps late,
// each seeded and the same run twice; wall segments repel, stop Box2D bodies and are validated.
#include <doctest/doctest.h>

#include <cmath>

#include "support.hpp"
#include "swarmbox/control/potential.hpp"
#include "swarmbox/controller.hpp"
#include "swarmbox/all.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

// what the last run's controller was shown, step by step
std::vector<State> g_seen;

struct Recorder : Controller {
  explicit Recorder(const ControllerParams&) {}
  void compute(const World&, const State& s, Controls& u) override {
    g_seen.push_back(s);
    for (std::size_t i = 0; i < s.size(); ++i) u.set(i, {0.1, 0.0});
  }
};
const bool registered = (register_controller<Recorder>("test_sensing_recorder"), true);

std::string recorder_world(const std::string& extra) {
  return "seed: 5\ntime: {dt: 0.1, duration: 20}\nphysics: euler\nrobots:\n  - model: single_integrator\n"
         "    count: 20\n    position: {lattice: {min: [0, 0], max: [10, 10]}}\ncontroller: {type: test_sensing_recorder}\n" +
         extra;
}

}  // namespace

TEST_CASE("sensing noise has the stated σ on what the controller sees, and the true state moves exactly") {
  REQUIRE(registered);
  g_seen.clear();
  Simulation sim(world_from_yaml(recorder_world("sensing: {position_noise: 0.05, velocity_noise: 0.2}\n"), "t.yaml"));
  std::vector<State> truth;
  while (!sim.done()) {
    truth.push_back(sim.state());
    sim.step();
  }
  REQUIRE(g_seen.size() == truth.size());
  double sum2 = 0.0, vsum2 = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < truth.size(); ++k)
    for (std::size_t i = 0; i < truth[k].size(); ++i) {
      sum2 += std::pow(g_seen[k].x[i] - truth[k].x[i], 2) + std::pow(g_seen[k].y[i] - truth[k].y[i], 2);
      vsum2 += std::pow(g_seen[k].vx[i] - truth[k].vx[i], 2) + std::pow(g_seen[k].vy[i] - truth[k].vy[i], 2);
      count += 2;
    }
  CHECK(std::sqrt(sum2 / static_cast<double>(count)) == doctest::Approx(0.05).epsilon(0.05));
  CHECK(std::sqrt(vsum2 / static_cast<double>(count)) == doctest::Approx(0.2).epsilon(0.05));
  // the true state is untouched: every robot moved 0.1 m/s × 20 s
  CHECK(sim.state().x[0] - truth.front().x[0] == doctest::Approx(2.0));
  // the same seed, the same noise; another seed, other noise
  const auto first = g_seen;
  g_seen.clear();
  simulate(world_from_yaml(recorder_world("sensing: {position_noise: 0.05, velocity_noise: 0.2}\n"), "t.yaml"));
  CHECK(g_seen[7].x[3] == first[7].x[3]);
  g_seen.clear();
  simulate(world_from_yaml(recorder_world("sensing: {position_noise: 0.05}\n"), "t.yaml", {{"seed", "6"}}));
  CHECK(g_seen[7].x[3] != first[7].x[3]);
}

TEST_CASE("a delay of k steps shows the controller the state of step t − k, and the clock of step t") {
  g_seen.clear();
  Simulation sim(world_from_yaml(recorder_world("network: {type: complete, delay: 7}\n"), "t.yaml"));
  std::vector<State> truth;
  while (!sim.done()) {
    truth.push_back(sim.state());
    sim.step();
  }
  for (std::size_t k : {0, 3, 7, 8, 50, 150}) {
    CAPTURE(k);
    const std::size_t heard = k >= 7 ? k - 7 : 0;
    CHECK(g_seen[k].x[4] == truth[heard].x[4]);
    CHECK(g_seen[k].step == static_cast<std::int64_t>(k));
  }
}

TEST_CASE("a lossy network loses each message at the stated rate, the same messages on every run") {
  const World w = world_from_yaml(
      "seed: 3\ntime: {dt: 0.01, duration: 5}\nphysics: euler\nrobots:\n  - model: single_integrator\n    count: 10\n"
      "    position: {uniform: {min: [-1, -1], max: [1, 1]}}\ncontroller: {type: consensus}\n"
      "network: {type: complete, dropout: 0.3}\n",
      "t.yaml");
  Network a(*w.network, 10, w.seed), b(*w.network, 10, w.seed);
  const State s = initial_state(w);
  std::size_t kept = 0, total = 0;
  for (int step = 0; step < 500; ++step) {
    a.update(s);
    b.update(s);
    REQUIRE(a.neighbors().index == b.neighbors().index);
    kept += a.neighbors().index.size();
    total += 90;
  }
  CHECK(!a.complete());
  CHECK(static_cast<double>(kept) / static_cast<double>(total) == doctest::Approx(0.7).epsilon(0.02));
  // consensus still reached (connected on average), and the outputs say the network was lossy
  const RunResult r = simulate(w);
  REQUIRE(r.consensus);
  CHECK(r.consensus->final_disagreement < 1e-3);
  const RunResult again = simulate(w);
  CHECK(again.final.x[3] == r.final.x[3]);
  CHECK(imperfections_of(w) == "messages lost with p = 0.3 each step");
}

TEST_CASE("bad sensing and network values are refused at their key") {
  const std::string head = "time: {dt: 0.1, duration: 1}\nrobots:\n  - model: single_integrator\n    count: 2\n"
                           "    position: [[0, 0], [1, 0]]\n";
  CHECK(has(world_error_of(head + "sensing: {position_noise: -1}\n").what(), "sensing.position_noise: must be ≥ 0"));
  CHECK(has(world_error_of(head + "network: {type: complete, dropout: 1}\n").what(), "network.dropout: must be a probability in [0, 1)"));
  CHECK(has(world_error_of(head + "network: {type: complete, delay: -2}\n").what(), "network.delay: must be a number of steps"));
  CHECK(has(world_error_of(head + "walls: [{from: [3, 3], to: [3, 3]}]\n").what(), "walls[0]: a wall of zero length"));
  CHECK(has(world_error_of(head + "walls: [{from: [0, -1], to: [0, 1]}]\n").what(), "starts across wall 0"));
}

TEST_CASE("a wall repels like a point obstacle at its nearest point, Box2D's walls stop robots, contacts are counted") {
  PotentialFieldSpec spec;
  spec.alpha = 0.0;
  spec.walls = {{{0.0, -1.0}, {0.0, 1.0}, false}};
  const Vec2 p{0.3, 0.4};
  const Vec2 g = potential_gradient(spec, {}, p);
  const double h = 1e-6;
  const Vec2 numeric{(potential(spec, {}, p + Vec2{h, 0}) - potential(spec, {}, p - Vec2{h, 0})) / (2 * h),
                     (potential(spec, {}, p + Vec2{0, h}) - potential(spec, {}, p - Vec2{0, h})) / (2 * h)};
  CHECK(norm(g - numeric) < 1e-6);
  CHECK(g.y == doctest::Approx(0.0));  // across the wall, not along it
  const std::string yaml =
      "time: {dt: 0.01, duration: 3}\nwalls: [{from: [1, -1], to: [1, 1]}]\nrobots:\n  - model: single_integrator\n"
      "    radius: 0.1\n    position: [0, 0]\ncontroller: {type: go_to_goal, goal: [3, 0], speed_limit: 1}\n";
  const RunResult box2d = simulate(world_from_yaml(yaml, "t.yaml"));
  CHECK(box2d.final.x[0] < 1.0);  // held by the wall
  CHECK(box2d.final.x[0] > 0.85);
  const RunResult euler = simulate(world_from_yaml(yaml, "t.yaml", {{"physics", "euler"}}));
  CHECK(euler.final.x[0] > 2.5);  // nothing stops it
  CHECK(euler.collisions.robot_wall == 1);
  REQUIRE(!euler.collisions.pairs.empty());
  CHECK(euler.collisions.pairs[0].pair.kind == PairKind::robot_wall);
}

TEST_CASE("the walls_corridor world: every robot goes through the gap without touching a wall") {
  const World w = lab_world("walls_corridor.yaml");
  StateLog log;
  const RunResult r = run_logged(w, log);
  CHECK(r.collisions.robot_wall == 0);
  REQUIRE(r.navigation);
  CHECK(r.navigation->all_reached());
  for (const State& s : log.states)
    for (std::size_t i = 0; i < s.size(); ++i)
      if (std::abs(s.x[i] - 2.0) < 0.1) CHECK(std::abs(s.y[i]) < 0.6 - 0.1);  // in the gap, clear of its edges
}
