#pragma once
// Splitting per-robot work over the machine's cores. Each robot's result depends only on the
// state, so the split changes nothing in the output: runs stay byte-identical.
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace swarmbox {

/// Below this many robots a thread costs more than it saves.
inline constexpr std::size_t kParallelFrom = 8192;

/// Calls f(begin, end) over [0, n) in contiguous chunks, one per core when n is large.
template <class F>
void parallel_for(std::size_t n, F&& f) {
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  if (n < kParallelFrom || cores == 1) {
    f(std::size_t{0}, n);
    return;
  }
  std::vector<std::thread> workers;
  const std::size_t chunk = (n + cores - 1) / cores;
  for (std::size_t c = 1; c < cores; ++c) {
    const std::size_t begin = std::min(n, c * chunk), end = std::min(n, begin + chunk);
    workers.emplace_back([&f, begin, end] { f(begin, end); });
  }
  f(std::size_t{0}, std::min(n, chunk));
  for (std::thread& w : workers) w.join();
}

}  // namespace swarmbox
