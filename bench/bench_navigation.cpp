// Benchmarks of one simulation step's parts on a navigation world of N robots among obstacles:
// the controller, the collision monitor, and each backend's step — next to bare Box2D stepping of
// the same bodies, the floor any Box2D-backed simulator pays. Run: build/swarmbox_bench
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <string>

#include "bare_box2d.hpp"
#include "swarmbox/control/builtin.hpp"
#include "swarmbox/world_files/world_loader.hpp"
#include "swarmbox/sim/backend.hpp"
#include "swarmbox/sim/collision.hpp"
#include "swarmbox/sim/dynamics.hpp"
#include "swarmbox/simulation.hpp"

using namespace swarmbox;

namespace {

// N single integrators spread over a square that keeps about one robot per 4 m², 16 obstacles, and
// a goal so far away that every robot cruises at vmax: the swarm translates without piling up, so a
// step costs the same however many the benchmark times.
World navigation_world(std::int64_t n, const char* physics) {
  const double side = 2.0 * std::sqrt(static_cast<double>(n));
  std::string yaml =
      "name: bench\nseed: 3\ntime: {dt: 0.01, duration: 1}\nphysics: " + std::string(physics) + "\nobstacles:\n";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      yaml += "  - {center: [" + std::to_string(side * (i + 0.5) / 4) + ", " + std::to_string(side * (j + 0.5) / 4) +
              "], radius: 0.1}\n";
  yaml += "robots:\n  - model: single_integrator\n    radius: 0.05\n    count: " + std::to_string(n) +
          "\n    position: {uniform: {min: [0, 0], max: [" + std::to_string(side) + ", " + std::to_string(side) +
          "]}}\ncontroller: {type: potential_field, goal: [" + std::to_string(side + 1e5) + ", " +
          std::to_string(side / 2) + "], vmax: 1}\n";
  try {
    return world_from_yaml(yaml, "bench.yaml");
  } catch (const WorldError&) {
    // a random robot may land on an obstacle: nudge the seed
    return world_from_yaml(yaml.replace(yaml.find("seed: 3"), 7, "seed: 4"), "bench.yaml");
  }
}

// items_per_second is robot-steps per second
void set_robot_steps(benchmark::State& st, std::int64_t n) {
  st.SetItemsProcessed(st.iterations() * n);
}

// Box2D's first steps build its contact pairs for every body: keep them out of the timing.
constexpr int kWarmUpSteps = 3;

void BM_Controller(benchmark::State& st) {
  const World world = navigation_world(st.range(0), "euler");
  State s = initial_state(world);
  Controls u{std::vector<double>(s.size()), std::vector<double>(s.size())};
  for (auto _ : st) {
    compute_controls(world, s, nullptr, u);
    benchmark::DoNotOptimize(u.ux.data());
  }
  set_robot_steps(st, st.range(0));
}

void BM_CollisionMonitor(benchmark::State& st) {
  const World world = navigation_world(st.range(0), "euler");
  const State s = initial_state(world);
  CollisionMonitor monitor(world);
  for (auto _ : st) monitor.observe(s);
  set_robot_steps(st, st.range(0));
}

// The whole step of the simulation loop: control, collision check, backend step.
void BM_FullStep(benchmark::State& st, const char* physics) {
  const World world = navigation_world(st.range(0), physics);
  State s = initial_state(world);
  Controls u{std::vector<double>(s.size()), std::vector<double>(s.size())};
  auto backend = make_backend(world, s);
  CollisionMonitor monitor(world);
  auto step = [&] {
    compute_controls(world, s, nullptr, u);
    for (std::size_t i = 0; i < s.size(); ++i) apply_commanded_velocity(world.robots[i].model, i, u, s);
    monitor.observe(s);
    backend->step(u, s);
    ++s.step;
  };
  for (int k = 0; k < kWarmUpSteps; ++k) step();
  for (auto _ : st) step();
  set_robot_steps(st, st.range(0));
}

// Box2D alone: the same bodies at the same speeds, no controller, no checks.
void BM_BareBox2D(benchmark::State& st) {
  const World world = navigation_world(st.range(0), "box2d");
  const b2Vec2 cruise(1.0f, 0.0f);
  auto b2world = bench::bare_box2d(world, &cruise);
  for (int k = 0; k < kWarmUpSteps; ++k) b2world->Step(0.01f, 8, 3);
  for (auto _ : st) b2world->Step(0.01f, 8, 3);
  set_robot_steps(st, st.range(0));
}

}  // namespace

BENCHMARK(BM_Controller)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CollisionMonitor)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullStep, euler, "euler")->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullStep, box2d, "box2d")->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareBox2D)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
