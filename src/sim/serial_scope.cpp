#include "swarmbox/sim/serial_scope.hpp"

#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {
namespace detail {
thread_local bool serial_here = false;  // read by run_chunks (parallel.cpp)
}  // namespace detail

SerialScope::SerialScope(bool serial) : was_(detail::serial_here) {
  detail::serial_here = was_ || serial;
}

SerialScope::~SerialScope() {
  detail::serial_here = was_;
}

SplitChooser::SplitChooser(std::size_t robots)
    : active_(robots >= kParallelFrom && robots < kChooseBelow && worker_threads() > 1) {}

// the trials: kTrials / 2 steps on the workers, then as many alone; the first two of each half are
// not timed (the workers' spin and sleep carry over from the steps before: alternating step by step
// timed that hand-over rather than the split)
namespace {
// trials from step 2 of every kEvery (after the first steps' fresh memory)
constexpr std::int64_t kFirst = 2, kHalf = SplitChooser::kTrials / 2, kSettle = 2;

// step k's place among the trials: 0 .. kTrials − 1 inside them
std::int64_t trial_index(std::int64_t k) {
  return k % SplitChooser::kEvery - kFirst;
}
}  // namespace

bool SplitChooser::trial_at(std::int64_t k) const {
  const std::int64_t t = trial_index(k);
  return active_ && t >= 0 && t < kTrials;
}

bool SplitChooser::serial_at(std::int64_t k) const {
  return trial_at(k) ? trial_index(k) >= kHalf : serial_;
}

void SplitChooser::took(std::int64_t k, double seconds) {
  if (!trial_at(k)) return;
  if (trial_index(k) % kHalf >= kSettle) (serial_at(k) ? serial_time_ : workers_time_) += seconds;
  if (trial_index(k) == kTrials - 1) {  // the last trial: choose, and start afresh for the next ones
    serial_ = serial_time_ < workers_time_;
    serial_time_ = workers_time_ = 0.0;
  }
}

}  // namespace swarmbox
