#pragma once
// Stopping long work from outside: a signal handler or another thread raises a flag, and each long
// phase (stepping, figures, frames, video, copying the trajectory) checks it often enough to stop
// within a second. The same places tell a watcher, when there is one, how far they got.
#include <atomic>
#include <cstddef>
#include <stdexcept>

namespace swarmbox {

/// The work was stopped through its cancel flag.
class RunCancelled : public std::runtime_error {
 public:
  RunCancelled() : std::runtime_error("run cancelled") {}
};

/// Someone watching long work (the command line's progress display): told which phase it is in
/// ("figures", "frames", "video") and how many of its units are done. Called from the thread that
/// does the work.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void progress(const char* phase, std::size_t done, std::size_t total) = 0;
};

/// A view of someone's flag (empty: never raised, by default), and of their progress display.
class CancelFlag {
 public:
  CancelFlag() = default;
  explicit CancelFlag(const std::atomic<bool>* flag, ProgressSink* watcher = nullptr)
      : flag_(flag), watcher_(watcher) {}
  /// Tells the watcher, if any, that `done` of `total` units of `phase` are done.
  void progress(const char* phase, std::size_t done, std::size_t total) const {
    if (watcher_) watcher_->progress(phase, done, total);
  }
  bool raised() const { return flag_ && flag_->load(std::memory_order_relaxed); }
  /// The flag itself, for options that take one (nullptr: never raised).
  const std::atomic<bool>* flag() const { return flag_; }
  /// Throws RunCancelled when raised.
  void check() const {
    if (raised()) throw RunCancelled();
  }

 private:
  const std::atomic<bool>* flag_ = nullptr;
  ProgressSink* watcher_ = nullptr;
};

}  // namespace swarmbox
