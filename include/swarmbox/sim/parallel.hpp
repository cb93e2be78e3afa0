#pragma once
// Splitting per-robot work over the machine's cores. Each robot's result depends only on the
// state, so the split changes nothing in the output: runs stay byte-identical whatever the number
// of threads (SWARMBOX_THREADS=K sets it; default: one per core).
#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

namespace swarmbox {

/// Below this many robots a split costs more than it saves.
inline constexpr std::size_t kParallelFrom = 1000;

/// One worker's slot in a per-part array, on a cache line of its own: workers writing neighbouring
/// slots would otherwise take the line from each other at every write.
template <class T>
struct alignas(64) PerWorker {
  T value;
};

/// Threads parallel_for uses: SWARMBOX_THREADS if set (≥ 1), else the number of cores.
std::size_t worker_threads();

/// Runs task(c) for c in [0, chunks) on the process's persistent workers (the caller takes chunk
/// 0) and returns when all are done. Called from inside a task, or while another caller holds the
/// workers, it runs the chunks on the calling thread: never a deadlock, the same result.
void run_chunks(std::size_t chunks, const std::function<void(std::size_t)>& task);

/// Below this many robots a loop of a few operations per robot (a copy, a check, an Euler step)
/// costs less on one thread than the workers' hand-over: at 1,000 robots such a loop takes about
/// a microsecond, as long as waking the workers and waiting for them (measured: a 1,000-robot
/// flock's step 5-8% faster with them on one thread, a 4,000-robot one 3% slower).
inline constexpr std::size_t kParallelLightFrom = 2048;

/// Calls f(begin, end) over [0, n) in contiguous chunks, one per worker when n is at least
/// `from` (kParallelLightFrom for loops of a few operations per robot).
template <class F>
void parallel_for(std::size_t n, F&& f, std::size_t from = kParallelFrom) {
  const std::size_t threads = worker_threads();
  if (n < from || threads == 1) {
    f(std::size_t{0}, n);
    return;
  }
  const std::size_t chunk = (n + threads - 1) / threads;
  run_chunks(threads, [&](std::size_t c) {
    const std::size_t begin = std::min(n, c * chunk), end = std::min(n, begin + chunk);
    if (begin < end) f(begin, end);
  });
}

/// Sorts v (by <) on the workers: each sorts a block, then the blocks are merged. Equal elements
/// must be indistinguishable (the order among them is not stable).
template <class T>
void parallel_sort(std::vector<T>& v) {
  const std::size_t threads = worker_threads(), n = v.size();
  if (n < 16 * kParallelFrom || threads == 1) {
    std::sort(v.begin(), v.end());
    return;
  }
  auto cut = [&](std::size_t c) { return v.begin() + static_cast<std::ptrdiff_t>(n * c / threads); };
  run_chunks(threads, [&](std::size_t c) { std::sort(cut(c), cut(c + 1)); });
  for (std::size_t c = 1; c < threads; ++c) std::inplace_merge(v.begin(), cut(c), cut(c + 1));
}

}  // namespace swarmbox
