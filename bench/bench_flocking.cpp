// Benchmarks of flocking at swarm scale: N double integrators on a lattice (1 per m²), R1 + R2 + R3
// over a radius network (ρ = 1.7 m, about 9 neighbours each). Side by side in one run:
//   - the full step of the simulation loop in each backend (network, controller, collision check,
//     flocking metrics, backend step),
//   - bare Box2D stepping of the same bodies (the floor any Box2D-backed simulator pays),
//   - the controller alone (neighbour search + law), and an all-pairs O(N²) loop computing the same
//     law (what a hand-written loop does).
// Run: build/swarmbox_bench_flocking   (items_per_second = robot-steps per second)
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <cmath>
#include <string>

#include "bare_box2d.hpp"
#include "swarmbox/analysis/flocking_metrics.hpp"
#include "swarmbox/control/builtin.hpp"
#include "swarmbox/control/potential.hpp"
#include "swarmbox/world_files/world_loader.hpp"
#include "swarmbox/sim/backend.hpp"
#include "swarmbox/sim/collision.hpp"
#include "swarmbox/sim/dynamics.hpp"
#include "swarmbox/sim/network.hpp"

using namespace swarmbox;

namespace {

World flock(std::int64_t n, const char* physics) {
  const double side = std::sqrt(static_cast<double>(n)) - 1.0;
  const std::string yaml = "name: bench\nseed: 1\ntime: {dt: 0.01, duration: 1000}\nphysics: " + std::string(physics) +
                           "\nrobots:\n  - model: double_integrator\n    radius: 0.1\n    count: " + std::to_string(n) +
                           "\n    position: {lattice: {min: [0, 0], max: [" + std::to_string(side) + ", " +
                           std::to_string(side) +
                           "], jitter: 0.6}}\n    velocity: {normal: {mean: [1, 0.3], std: 0.5}}\n"
                           "network: {type: radius, rho: 1.7}\ncontroller: {type: flocking, alpha: 0.5, beta: 0.05, "
                           "gamma: 0.1, separation: {kind: power, n: 1}}\n";
  return world_from_yaml(yaml, "bench.yaml");
}

void robot_steps(benchmark::State& st, std::int64_t n) {
  st.SetItemsProcessed(st.iterations() * n);
}

// Box2D's first steps build its contact pairs for every body: keep them out of the timing.
constexpr int kWarmUpSteps = 3;

void BM_FullStep(benchmark::State& st, const char* physics) {
  const World world = flock(st.range(0), physics);
  const auto& spec = std::get<FlockingSpec>(world.controller);
  State s = initial_state(world);
  Controls u{std::vector<double>(s.size()), std::vector<double>(s.size())};
  Network network(*world.network, s.size());
  auto backend = make_backend(world, s);
  CollisionMonitor collisions(world);
  FlockingTracker metrics(world, spec);
  auto step = [&] {
    network.update(s);
    compute_controls(world, s, &network, u);
    collisions.observe(s);
    metrics.observe(s, network, collisions.step_robot_clearance());
    backend->step(u, s);
    ++s.step;
    s.time = static_cast<double>(s.step) * world.time.dt;
  };
  for (int k = 0; k < kWarmUpSteps; ++k) step();
  for (auto _ : st) step();
  robot_steps(st, st.range(0));
}

void BM_BareBox2D(benchmark::State& st) {
  auto b2world = bench::bare_box2d(flock(st.range(0), "box2d"));
  for (int k = 0; k < kWarmUpSteps; ++k) b2world->Step(0.01f, 8, 3);
  for (auto _ : st) b2world->Step(0.01f, 8, 3);
  robot_steps(st, st.range(0));
}

// neighbour search + law
void BM_Controller(benchmark::State& st) {
  const World world = flock(st.range(0), "euler");
  const State s = initial_state(world);
  Controls u{std::vector<double>(s.size()), std::vector<double>(s.size())};
  Network network(*world.network, s.size());
  for (auto _ : st) {
    network.update(s);
    compute_controls(world, s, &network, u);
    benchmark::DoNotOptimize(u.ux.data());
  }
  robot_steps(st, st.range(0));
}

// The parts of the step beside the controller, one at a time.
void BM_StepPart(benchmark::State& st, int part) {
  const World world = flock(st.range(0), "euler");
  const auto& spec = std::get<FlockingSpec>(world.controller);
  State s = initial_state(world);
  Controls u{std::vector<double>(s.size()), std::vector<double>(s.size())};
  Network network(*world.network, s.size());
  network.update(s);
  CollisionMonitor collisions(world);
  FlockingTracker metrics(world, spec);
  auto backend = make_backend(world, s);
  collisions.observe(s);
  for (auto _ : st) {
    if (part == 0) collisions.observe(s);
    if (part == 1) metrics.observe(s, network, collisions.step_robot_clearance());
    if (part == 2) backend->step(u, s);
  }
  robot_steps(st, st.range(0));
}

// The same law, every robot tested against every other: O(N²).
void BM_AllPairsController(benchmark::State& st) {
  const World world = flock(st.range(0), "euler");
  const auto& spec = std::get<FlockingSpec>(world.controller);
  const State s = initial_state(world);
  const double rho2 = world.network->rho * world.network->rho;
  Controls u{std::vector<double>(s.size()), std::vector<double>(s.size())};
  for (auto _ : st) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      double ax = 0, ay = 0;
      for (std::size_t j = 0; j < s.size(); ++j) {
        const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
        if (j == i || dx * dx + dy * dy >= rho2) continue;
        const Vec2 sep = -repulsive_gradient(spec.separation, 1.0, {-dx, -dy});
        ax += spec.alpha * (s.vx[j] - s.vx[i]) + spec.beta * dx + spec.gamma * sep.x;
        ay += spec.alpha * (s.vy[j] - s.vy[i]) + spec.beta * dy + spec.gamma * sep.y;
      }
      u.ux[i] = ax;
      u.uy[i] = ay;
    }
    benchmark::DoNotOptimize(u.ux.data());
  }
  robot_steps(st, st.range(0));
}

}  // namespace

BENCHMARK_CAPTURE(BM_FullStep, euler, "euler")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_FullStep, box2d, "box2d")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_StepPart, collisions, 0)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_StepPart, metrics, 1)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_StepPart, euler_backend, 2)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BareBox2D)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Controller)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AllPairsController)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AllPairsController)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

BENCHMARK_MAIN();
