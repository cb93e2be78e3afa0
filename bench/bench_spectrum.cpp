// The graph analysis of a consensus world's network at t = 0, dense (the full spectrum: O(N³)
// time, N² memory) beside sparse (components, the spectrum's smallest and largest eigenvalues by
// Lanczos: about O(edges)), on the starts users write: N robots uniform at 1 per m², a radius
// network of ρ = 1.7 m (about 9 neighbours each, one giant component and a few stragglers).
// Run: build/swarmbox_bench_spectrum
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "swarmbox/analysis/spectral.hpp"
#include "swarmbox/sim/adjacency.hpp"
#include "swarmbox/world_files/world_loader.hpp"

using namespace swarmbox;

namespace {

World radius_consensus(std::int64_t n) {
  const std::string side = std::to_string(std::sqrt(static_cast<double>(n)));
  return world_from_yaml("name: bench\nseed: 1\ntime: {dt: 0.01, duration: 1}\nphysics: euler\nrobots:\n"
                         "  - {model: single_integrator, radius: 0, count: " + std::to_string(n) +
                             ", position: {uniform: {min: [0, 0], max: [" + side + ", " + side + "]}}}\n"
                             "network: {type: radius, rho: 1.7}\ncontroller: {type: consensus}\n",
                         "bench.yaml");
}

void BM_DenseSpectrum(benchmark::State& state) {
  const World world = radius_consensus(state.range(0));
  const State s0 = initial_state(world);
  for (auto _ : state) benchmark::DoNotOptimize(analyze_graph(adjacency_matrix(*world.network, s0), false));
}

void BM_SparseSpectrum(benchmark::State& state) {
  const World world = radius_consensus(state.range(0));
  const State s0 = initial_state(world);
  for (auto _ : state) benchmark::DoNotOptimize(analyze_network(*world.network, s0, 0));
}

// The named families whose spectrum crowds at both ends (λ₂ ≈ π²/N², λ_max just below 4): the
// graphs the sparse solver once failed on (issue 50)
void BM_NamedGraphSpectrum(benchmark::State& state, const char* named) {
  const World world = world_from_yaml(
      "name: bench\ntime: {dt: 0.01, duration: 1}\nphysics: euler\nrobots:\n"
      "  - {model: single_integrator, radius: 0, count: " + std::to_string(state.range(0)) +
          ", position: {uniform: {min: [0, 0], max: [100, 100]}}}\nnetwork: {type: graph, named: " + named +
          "}\ncontroller: {type: consensus}\n",
      "bench.yaml");
  const State s0 = initial_state(world);
  for (auto _ : state) benchmark::DoNotOptimize(analyze_network(*world.network, s0));
}

}  // namespace

BENCHMARK_CAPTURE(BM_NamedGraphSpectrum, path, "path")->Arg(1500)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NamedGraphSpectrum, cycle, "cycle")->Arg(1500)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseSpectrum)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SparseSpectrum)->Arg(500)->Arg(1000)->Arg(2000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
