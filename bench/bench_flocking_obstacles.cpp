// Benchmarks of flocks among obstacles at swarm scale: k² double integrators on a jittered lattice
// at Olfati-Saber's spacing d = 7 m (about 6 neighbours within r = 8.4 m), one circular obstacle
// (R = 1.5 m) per 100 robots between them — 100 obstacles at N = 10,000, 1,024 at N = 99,856 — and
// each law's whole step through the Simulation loop (network, law with every obstacle term,
// collision check, flocking and lattice metrics, euler step), side by side in one run:
//   - Reynolds' three rules with Khatib avoidance (influence d′ = 4.2 m) and a goal,
//   - Olfati-Saber's α-, β- and γ-terms.
// Obstacles are found through the obstacle grid, so the cost per robot should not grow with N.
// Run: build/swarmbox_bench_obstacles   (items_per_second = robot-steps per second)
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "swarmbox/world_files/world_loader.hpp"
#include "swarmbox/simulation.hpp"

using namespace swarmbox;

namespace {

constexpr double kSpacing = 7.0;

World obstacle_flock(std::int64_t k, bool olfati_saber) {
  const double side = kSpacing * static_cast<double>(k - 1);
  std::string yaml = "name: bench\nseed: 1\ntime: {dt: 0.01, duration: 100000}\nphysics: euler\nobstacles:\n";
  // at lattice corners, between four robots: the jitter (±0.3 of the spacing) keeps them 1.9 m clear
  for (std::int64_t a = 5; a + 1 < k; a += 10)
    for (std::int64_t b = 5; b + 1 < k; b += 10)
      yaml += "  - {center: [" + std::to_string((static_cast<double>(a) + 0.5) * kSpacing) + ", " +
              std::to_string((static_cast<double>(b) + 0.5) * kSpacing) + "], radius: 1.5}\n";
  yaml += "robots:\n  - model: double_integrator\n    radius: 0.2\n    count: " + std::to_string(k * k) +
          "\n    position: {lattice: {min: [0, 0], max: [" + std::to_string(side) + ", " + std::to_string(side) +
          "], jitter: 0.6}}\n    velocity: {normal: {mean: [1, 0.3], std: 0.5}}\n"
          "network: {type: radius, rho: 8.4}\n";
  const std::string goal = "goal: {position: [" + std::to_string(2 * side) + ", " + std::to_string(side / 2) + "]}";
  yaml += olfati_saber ? "controller: {type: flocking, law: olfati_saber, d: 7, r: 8.4, c1_gamma: 0.01, " + goal + "}\n"
                       : "controller: {type: flocking, alpha: 0.5, beta: 0.05, gamma: 1, separation: {kind: power, n: "
                         "1}, avoid: {beta: 2, kind: khatib, influence: 4.2}, " +
                             goal.substr(0, goal.size() - 1) + ", gain: 0.01}}\n";
  return world_from_yaml(yaml, "bench.yaml");
}

// Simulation::step, the loop every interface runs, after a few steps of warm-up
void BM_ObstacleFlockStep(benchmark::State& st, bool olfati_saber) {
  Simulation sim(obstacle_flock(st.range(0), olfati_saber));
  for (int k = 0; k < 3; ++k) sim.step();
  for (auto _ : st) sim.step();
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(sim.size()));
  st.counters["obstacles"] = static_cast<double>(sim.world().obstacles.size());
}

}  // namespace

BENCHMARK_CAPTURE(BM_ObstacleFlockStep, reynolds_avoid, false)
    ->Arg(100)
    ->Arg(316)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ObstacleFlockStep, olfati_saber, true)
    ->Arg(100)
    ->Arg(316)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
