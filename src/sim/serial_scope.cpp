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
constexpr std::int64_t kHalf = SplitChooser::kTrials / 2, kSettle = 2;
}  // namespace

bool SplitChooser::trial_at(std::int64_t k) const {
  const std::int64_t at = k % kEvery;
  return active_ && at >= 2 && at < 2 + kTrials;
}

bool SplitChooser::serial_at(std::int64_t k) const {
  return trial_at(k) ? (k % kEvery - 2 >= kHalf) : serial_;
}

void SplitChooser::took(std::int64_t k, double seconds) {
  if (!trial_at(k)) return;
  const std::int64_t in_half = (k % kEvery - 2) % kHalf;
  if (in_half >= kSettle) (serial_at(k) ? serial_time_ : workers_time_) += seconds;
  if (k % kEvery == 1 + kTrials) {  // the last trial: choose, and start afresh for the next ones
    serial_ = serial_time_ < workers_time_;
    serial_time_ = workers_time_ = 0.0;
  }
}

}  // namespace swarmbox
