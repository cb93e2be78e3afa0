// Integrators' headings are worked out only at the steps someone reads them (pending_headings.hpp):
// what is read is the same, to the bit, as when they were taken at every step.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "support.hpp"
#include "swarmbox/controller.hpp"
#include "swarmbox/sim/dynamics.hpp"
#include "swarmbox/sim/pending_headings.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Keeps the headings of every `every`-th step, and says it reads them at those steps only
struct SparseHeadings : StepObserver {
  explicit SparseHeadings(std::int64_t every_) : every(every_) {}
  void observe(const State& s, const Controls&) override {
    if (s.step % every == 0) headings.emplace_back(s.heading.begin(), s.heading.end());
  }
  bool reads_headings(std::int64_t step) const override { return step % every == 0; }
  std::int64_t every;
  std::vector<std::vector<double>> headings;
};

// What the heading of each robot is at each step, by its definition: the direction of its last
// non-zero velocity (the world's initial heading before it ever moved), from the velocities of
// every step
std::vector<std::vector<double>> headings_by_definition(const World& world, const StateLog& log) {
  const State start = initial_state(world);
  std::vector<double> now(start.heading.begin(), start.heading.end());
  std::vector<std::vector<double>> steps;
  for (const State& s : log.states) {
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.vx[i] != 0.0 || s.vy[i] != 0.0) now[i] = std::atan2(s.vy[i], s.vx[i]);
    steps.push_back(now);
  }
  return steps;
}

// Runs `world` once with an observer that reads every step and once with one that reads every
// 7th step only: both read the headings the definition gives, and end in the same state
void check_lazily_read_headings_match(const World& world) {
  StateLog every_step;
  RunOptions all;
  all.observers = {&every_step};
  Simulation eager(world);
  eager.run(all);
  const std::vector<std::vector<double>> expected = headings_by_definition(world, every_step);
  for (std::size_t k = 0; k < expected.size(); ++k)
    for (std::size_t i = 0; i < world.robots.size(); ++i) {
      CAPTURE(k);
      CAPTURE(i);
      CHECK(same_bits(every_step.states[k].heading[i], expected[k][i]));
    }

  SparseHeadings sparse(7);
  RunOptions some;
  some.observers = {&sparse};
  Simulation lazy(world);
  lazy.run(some);
  REQUIRE(sparse.headings.size() == (expected.size() + 6) / 7);
  for (std::size_t j = 0; j < sparse.headings.size(); ++j)
    for (std::size_t i = 0; i < world.robots.size(); ++i) {
      CAPTURE(j);
      CAPTURE(i);
      CHECK(same_bits(sparse.headings[j][i], expected[7 * j][i]));
    }
  const State &a = eager.state(), &b = lazy.state();
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(same_bits(a.heading[i], b.heading[i]));
    CHECK(same_bits(a.x[i], b.x[i]));
    CHECK(same_bits(a.heading[i], expected.back()[i]));
  }
}

// A law of the user's own: it reads the headings it hears (as a user's law may) and pushes each
// robot along a fixed direction of its own, so that its velocity turns at every step
std::vector<std::vector<double>> heard;
struct HeadingReader : Controller {
  explicit HeadingReader(const ControllerParams&) {}
  void compute(const World&, const State& s, Controls& u) override {
    heard.emplace_back(s.heading.begin(), s.heading.end());
    for (std::size_t i = 0; i < s.size(); ++i) u.set(i, {0.3 * std::cos(double(i)), 0.3 * std::sin(double(i))});
  }
};
const bool reader_registered = (register_controller<HeadingReader>("test_heading_reader"), true);

}  // namespace

TEST_CASE("a user's law hearing the state late or noisily hears the headings of the state it hears") {
  for (const char* sensing : {"network: {type: complete, delay: 3}",
                              "network: {type: complete}\nsensing: {velocity_noise: 0.05}",
                              "network: {type: radius, rho: 2, delay: 2}"}) {
    CAPTURE(sensing);
    heard.clear();
    const World world = world_from_yaml(std::string(R"(name: late
seed: 2
time: {dt: 0.1, duration: 2}
physics: euler
robots:
  - {model: double_integrator, radius: 0.1, count: 6, position: {uniform: {min: [0, 0], max: [3, 3]}},
     velocity: {normal: {mean: [0.2, 0.1], std: 0.3}}}
)") + sensing + "\ncontroller: {type: test_heading_reader}\n");
    StateLog log;
    run_logged(world, log);
    const std::vector<std::vector<double>> expected = headings_by_definition(world, log);
    const std::int64_t delay = world.network->delay;
    const bool noisy = world.sensing.has_value();
    REQUIRE(heard.size() == expected.size());
    for (std::size_t k = 0; k < heard.size(); ++k)
      for (std::size_t i = 0; i < world.robots.size(); ++i) {
        CAPTURE(k);
        CAPTURE(i);
        // what is heard at step k is the state of step k − delay, its heading as that state had it
        // (noise is drawn on the positions and velocities heard, not on the heading)
        const std::size_t at = k >= static_cast<std::size_t>(delay) ? k - static_cast<std::size_t>(delay) : 0;
        CHECK(same_bits(heard[k][i], expected[at][i]));
      }
    CHECK((delay > 0 || noisy));
  }
}

TEST_CASE("a heading noted but not settled is the last noted velocity's, at rest the last one stays") {
  State s(3);
  s.heading[0] = 0.5, s.heading[1] = 0.25, s.heading[2] = -1.0;
  PendingHeadings pending(3);
  pending.note(0, {0.0, 2.0});
  pending.note(0, {-1.0, 0.0});  // only the last counts
  pending.note(1, {1.0, 1.0});
  pending.settle(s);
  CHECK(s.heading[0] == std::atan2(0.0, -1.0));
  CHECK(s.heading[1] == std::atan2(1.0, 1.0));
  CHECK(s.heading[2] == -1.0);  // never noted
  s.heading[1] = 3.0;
  pending.settle(s);  // nothing noted since: nothing changes
  CHECK(s.heading[1] == 3.0);

  // through set_velocity: at rest nothing is noted, so the direction before stays
  set_velocity(2, {0.0, -3.0}, s, &pending);
  set_velocity(2, {0.0, 0.0}, s, &pending);
  CHECK(s.heading[2] == -1.0);  // not yet settled
  CHECK(s.speed[2] == 0.0);
  pending.settle(s);
  CHECK(s.heading[2] == std::atan2(-3.0, 0.0));
}

TEST_CASE("integrators' headings settled only where read are those taken at every step, to the bit") {
  SUBCASE("single integrators of a consensus that come to rest exactly (the heading kept at rest)") {
    const World world = world_from_yaml(R"(name: meet
seed: 3
time: {dt: 0.05, duration: 8}
physics: euler
robots:
  - {model: single_integrator, radius: 0, count: 12, position: {normal: {mean: [0, 0], std: 1}}}
network: {type: complete}
controller: {type: consensus, gain: 1}
)");
    check_lazily_read_headings_match(world);
    // they do come to rest: every control is exactly 0 by the end, and the headings were kept
    Simulation sim(world);
    sim.run();
    CHECK(sim.result().final_controls.ux[0] == 0.0);
  }
  for (const char* physics : {"euler", "box2d"}) {
    SUBCASE(physics) {
      // double integrators flocking on a radius network (the walked path), uniform starts, overlaps
      check_lazily_read_headings_match(world_from_yaml(uniform_flock_yaml(300, 17, physics, 4, 0.02, 3)));
    }
  }
}

TEST_CASE("the state a caller reads between steps, by hand or after run(), has its headings settled") {
  const World world = world_from_yaml(R"(name: two
time: {dt: 0.1, duration: 1}
physics: euler
robots:
  - {model: double_integrator, radius: 0.1, count: 1, position: [0, 0], velocity: [1, 0]}
  - {model: double_integrator, radius: 0.1, count: 1, position: [5, 0], velocity: [0, 1]}
network: {type: complete}
controller: {type: flocking, alpha: 1, beta: 0, gamma: 0}
)");
  Simulation by_hand(world);
  const State& held = by_hand.state();  // held across steps, as a caller may
  while (!by_hand.done()) {
    by_hand.step();
    for (std::size_t i = 0; i < 2; ++i) CHECK(held.heading[i] == std::atan2(held.vy[i], held.vx[i]));
  }
  Simulation run(world);
  run.run();
  for (std::size_t i = 0; i < 2; ++i) CHECK(run.state().heading[i] == std::atan2(run.state().vy[i], run.state().vx[i]));
}

TEST_CASE("a run thrown out of mid-way leaves the state it holds with its headings settled") {
  struct FailsAtStep3 : StepObserver {
    void observe(const State& s, const Controls&) override {
      if (s.step == 3) throw std::runtime_error("an observer's failure");
    }
    bool reads_headings(std::int64_t) const override { return false; }
  } failing;
  Simulation sim(world_from_yaml(uniform_flock_yaml(50, 7, "euler", 5, 0.05, 1)));
  const State& held = sim.state();
  RunOptions options;
  options.observers = {&failing};
  CHECK_THROWS_WITH_AS(sim.run(options), "an observer's failure", std::runtime_error);
  for (std::size_t i = 0; i < held.size(); ++i) CHECK(held.heading[i] == std::atan2(held.vy[i], held.vx[i]));
}
