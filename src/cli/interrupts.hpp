#pragma once
// SIGINT, SIGTERM and SIGHUP, caught for a whole command: the handler only raises a flag, which the
// simulation, figures, frames, video and the trajectory copy check, so the command stops within a
// second, removes what it had written and exits with 128 + the signal's number.
#include <atomic>

namespace swarmbox::cli {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// The flag the handler raises.
  static const std::atomic<bool>* flag();
};

/// The exit status for an interrupted command: 128 + the last signal caught (130 for SIGINT).
int interrupted_status();

}  // namespace swarmbox::cli
