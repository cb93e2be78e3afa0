// Benchmarks on the starts users write, side by side in one run:
//   - a flock (R1 + R2 + R3, radius network ρ = 1.7 m, 1 robot per m²) from uniform random
//     starts, overlaps and all: the whole step of the Simulation in each backend, and bare Box2D
//     stepping of the same bodies (the floor any Box2D-backed simulator pays);
//   - the same flock from lattice starts (no overlaps, index order = spatial order);
//   - the over-packed crowd of worlds/swarm_navigation.yaml at 10,000 robots (their bodies cover
//     14× the box they start in): box2d against bare Box2D of the same bodies;
//   - trajectory.csv's text for 100,000 robots per recorded step (bytes per second).
// Run: build/swarmbox_bench_uniform   (items_per_second = robot-steps per second)
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <cmath>
#include <ostream>
#include <streambuf>
#include <string>

#include "bare_box2d.hpp"
#include "swarmbox/outputs/trajectory_csv.hpp"
#include "swarmbox/world_files/world_loader.hpp"
#include "swarmbox/simulation.hpp"

using namespace swarmbox;

namespace {

World flock(std::int64_t n, const std::string& physics, bool lattice) {
  const double side = std::sqrt(static_cast<double>(n));
  const std::string box = "[" + std::to_string(side) + ", " + std::to_string(side) + "]";
  const std::string position = lattice ? "{lattice: {min: [0, 0], max: " + box + ", jitter: 0.6}}"
                                       : "{uniform: {min: [0, 0], max: " + box + "}}";
  const std::string yaml = "name: bench\nseed: 1\ntime: {dt: 0.01, duration: 1000}\nphysics: " + physics +
                           "\nrobots:\n  - model: double_integrator\n    radius: 0.1\n    count: " + std::to_string(n) +
                           "\n    position: " + position +
                           "\n    velocity: {normal: {mean: [1, 0.3], std: 0.5}}\n"
                           "network: {type: radius, rho: 1.7}\ncontroller: {type: flocking, alpha: 0.5, beta: 0.05, "
                           "gamma: 0.1, separation: {kind: power, n: 1}}\n";
  return world_from_yaml(yaml, "bench.yaml");
}

World crowd(std::int64_t n) {
  return load_world(SWARMBOX_SOURCE_DIR "/worlds/swarm_navigation.yaml",
                    {{"robots[0].count", std::to_string(n)}, {"time.duration", "1000"}});
}

// Box2D's first steps build its contact pairs for every body: keep them out of the timing.
constexpr int kWarmUpSteps = 3;

void simulation_steps(benchmark::State& st, const World& world) {
  Simulation sim(world);
  for (int k = 0; k < kWarmUpSteps; ++k) sim.step();
  for (auto _ : st) sim.step();
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(world.robots.size()));
}

void bare_steps(benchmark::State& st, const World& world) {
  auto b2world = bench::bare_box2d(world);
  for (int k = 0; k < kWarmUpSteps; ++k) b2world->Step(0.01f, 8, 3);
  for (auto _ : st) b2world->Step(0.01f, 8, 3);
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(world.robots.size()));
}

void BM_UniformFlock(benchmark::State& st, const char* physics) {
  simulation_steps(st, flock(st.range(0), physics, false));
}
void BM_UniformFlockBareBox2D(benchmark::State& st) {
  bare_steps(st, flock(st.range(0), "box2d", false));
}
void BM_LatticeFlock(benchmark::State& st, const char* physics) {
  simulation_steps(st, flock(st.range(0), physics, true));
}
void BM_LatticeFlockBareBox2D(benchmark::State& st) {
  bare_steps(st, flock(st.range(0), "box2d", true));
}
void BM_Crowd(benchmark::State& st, const char* physics) {
  World world = crowd(st.range(0));
  world.physics = physics == std::string("euler") ? Physics::euler : Physics::box2d;
  simulation_steps(st, world);
}
void BM_CrowdBareBox2D(benchmark::State& st) {
  bare_steps(st, crowd(st.range(0)));
}

// A stream that counts what it is given and keeps none of it.
class CountingBuffer : public std::streambuf {
 public:
  std::int64_t bytes = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override { return bytes += n, n; }
  int_type overflow(int_type c) override { return ++bytes, c; }
};

void BM_TrajectoryCsv(benchmark::State& st) {
  Simulation sim(flock(st.range(0), "euler", false));
  for (int k = 0; k < 10; ++k) sim.step();  // numbers as they look a little into a run
  CountingBuffer sink;
  std::ostream out(&sink);
  TrajectoryCsvWriter csv(out, 1, 1'000'000);
  const Controls u = sim.controls();
  for (auto _ : st) csv.observe(sim.state(), u);
  csv.flush();
  st.SetBytesProcessed(sink.bytes);
}

}  // namespace

// the same 40 steps from the start at every N (a flock from random starts spreads out as it goes,
// so the cost per step changes with time): the per-robot cost compares across N
BENCHMARK_CAPTURE(BM_UniformFlock, euler, "euler")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Iterations(40)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UniformFlock, box2d, "box2d")->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UniformFlockBareBox2D)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LatticeFlock, euler, "euler")->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LatticeFlock, box2d, "box2d")->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LatticeFlockBareBox2D)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrajectoryCsv)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Crowd, box2d, "box2d")->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CrowdBareBox2D)->Arg(10000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
