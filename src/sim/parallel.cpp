#include "swarmbox/sim/parallel.hpp"

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace swarmbox {
namespace detail {
extern thread_local bool serial_here;  // a SerialScope's (serial_scope.cpp)
}  // namespace detail
namespace {

thread_local bool inside_task = false;

// Spins this long for the next task or the last chunk before sleeping: the steps of a run call
// several times per step, and waking a sleeping thread costs more than a short wait. A waiter
// whose last wait outlasted the spin (a video's frames, whose serial parts take milliseconds)
// spins only kShortSpin next time, leaving the core to threads with work (the video's encoder).
constexpr auto kSpin = std::chrono::microseconds(300);
constexpr auto kShortSpin = std::chrono::microseconds(20);

// Stores that bypassed the caches (SplatLayer's shapes) made visible to other threads before a
// task is reported done or handed out: the locks' ordering is not documented to cover them.
inline void publish_streamed_stores() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

// tells the core this is a wait loop, leaving its pipeline to a sibling hyperthread
inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// How long one waiter spins: the whole spin while waits stay within it, a short one after a wait
// that did not.
class SpinBudget {
 public:
  // true when ready() came true within the spin; else the caller sleeps and then calls waited()
  template <class Ready>
  bool spin_until(Ready ready) {
    start_ = std::chrono::steady_clock::now();
    const auto until = start_ + (long_ ? kSpin : kShortSpin);
    do {
      for (int k = 0; k < 64; ++k) {
        if (ready()) return long_ = true;
        pause();
      }
    } while (std::chrono::steady_clock::now() < until);
    return ready() && (long_ = true);
  }
  // after sleeping: whether the whole spin would have caught it
  void waited() { long_ = std::chrono::steady_clock::now() - start_ <= kSpin; }

 private:
  std::chrono::steady_clock::time_point start_;
  bool long_ = true;
};

// Workers that live as long as the process: starting threads for every step cost more than the
// work they shared at 10,000 robots.
class WorkerPool {
 public:
  explicit WorkerPool(std::size_t threads) {
    for (std::size_t w = 1; w < threads; ++w) workers_.emplace_back([this, w] { serve(w); });
  }

  // false when another caller has the workers
  bool try_run(std::size_t chunks, const std::function<void(std::size_t)>& task) {
    std::unique_lock busy(busy_, std::try_to_lock);
    if (!busy.owns_lock()) return false;
    publish_streamed_stores();
    {
      std::lock_guard lock(mutex_);
      task_ = &task;
      chunks_ = chunks;
      pending_.store(workers_.size());
      generation_.fetch_add(1);
    }
    wake_.notify_all();
    run_own(0, task);
    if (!caller_spin_.spin_until([&] { return pending_.load() == 0; })) {
      std::unique_lock lock(mutex_);
      done_.wait(lock, [&] { return pending_.load() == 0; });
      caller_spin_.waited();
    }
    std::lock_guard lock(mutex_);
    task_ = nullptr;
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    return true;
  }

 private:
  void run_own(std::size_t chunk, const std::function<void(std::size_t)>& task) {
    inside_task = true;
    try {
      // a worker takes every chunk congruent to its number (chunks ≤ threads: exactly one)
      for (std::size_t c = chunk; c < chunks_; c += workers_.size() + 1) task(c);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    publish_streamed_stores();
    inside_task = false;
  }

  void serve(std::size_t number) {
    std::uint64_t seen = 0;
    SpinBudget spin;
    for (;;) {
      if (!spin.spin_until([&] { return generation_.load() != seen; })) {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return generation_.load() != seen; });
        spin.waited();
      }
      const std::function<void(std::size_t)>* task;
      {
        std::lock_guard lock(mutex_);
        seen = generation_.load();
        task = task_;
      }
      run_own(number, *task);
      std::lock_guard lock(mutex_);
      if (pending_.fetch_sub(1) == 1) done_.notify_one();
    }
  }

  std::vector<std::thread> workers_;  // never joined: the pool lives until the process ends
  std::mutex busy_, mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t chunks_ = 0;
  std::atomic<std::size_t> pending_{0};
  std::atomic<std::uint64_t> generation_{0};
  std::exception_ptr error_;
  SpinBudget caller_spin_;  // the caller's wait for the last chunk (one caller at a time: busy_)
};

// A forked child has none of its parent's threads: it abandons the parent's pool (whose locks may
// be held) and starts its own on first use (Python's multiprocessing forks after a run).
WorkerPool* current = nullptr;
std::mutex creating;

WorkerPool& pool() {
  static const bool hooked = [] { return ::pthread_atfork(nullptr, nullptr, [] { current = nullptr; }) == 0; }();
  (void)hooked;
  std::lock_guard lock(creating);
  if (!current) current = new WorkerPool(worker_threads());  // lives until the process ends
  return *current;
}

}  // namespace

std::size_t worker_threads() {
  static const std::size_t threads = [] {
    if (const char* set = std::getenv("SWARMBOX_THREADS")) {
      char* end = nullptr;
      const long k = std::strtol(set, &end, 10);
      if (end != set && *end == '\0' && k >= 1) return static_cast<std::size_t>(std::min(k, 1024L));
    }
    return static_cast<std::size_t>(std::max(1u, std::thread::hardware_concurrency()));
  }();
  return threads;
}

void run_chunks(std::size_t chunks, const std::function<void(std::size_t)>& task) {
  if (inside_task || detail::serial_here || chunks <= 1 || !pool().try_run(chunks, task))
    for (std::size_t c = 0; c < chunks; ++c) task(c);
}

}  // namespace swarmbox
