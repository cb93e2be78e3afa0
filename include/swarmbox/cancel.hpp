#pragma once
// Stopping long work from outside: a signal handler or another thread raises a flag, and each long
// phase (stepping, figures, frames, video, copying the trajectory) checks it often enough to stop
// within a second.
#include <atomic>
#include <stdexcept>

namespace swarmbox {

/// The work was stopped through its cancel flag.
class RunCancelled : public std::runtime_error {
 public:
  RunCancelled() : std::runtime_error("run cancelled") {}
};

/// A view of someone's flag; empty (never raised) by default.
class CancelFlag {
 public:
  CancelFlag() = default;
  explicit CancelFlag(const std::atomic<bool>* flag) : flag_(flag) {}
  bool raised() const { return flag_ && flag_->load(std::memory_order_relaxed); }
  /// The flag itself, for options that take one (nullptr: never raised).
  const std::atomic<bool>* flag() const { return flag_; }
  /// Throws RunCancelled when raised.
  void check() const {
    if (raised()) throw RunCancelled();
  }

 private:
  const std::atomic<bool>* flag_ = nullptr;
};

}  // namespace swarmbox
