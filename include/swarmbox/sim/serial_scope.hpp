#pragma once
// Steps run on the calling thread alone. Below some size a step's hand-offs to the second worker
// cost more than the worker saves, and where that size lies moved with this machine's state
// (1,000 robots paid on one day and lost on the next), so a run times both ways and keeps the faster
// (SplitChooser). Only the thread doing the work changes: the chunks are the same, and so are the
// bits.
#include <cstddef>
#include <cstdint>

namespace swarmbox {

/// While alive (and `serial`), run_chunks on this thread runs every chunk itself, in order.
class SerialScope {
 public:
  explicit SerialScope(bool serial = true);
  ~SerialScope();
  SerialScope(const SerialScope&) = delete;
  SerialScope& operator=(const SerialScope&) = delete;

 private:
  bool was_;
};

/// Whether a run's steps go to the workers, decided by timing them: from step 2 (after the first
/// steps' fresh memory), kTrials / 2 steps on the workers and as many on the calling thread alone,
/// and the rest follow the faster, tried again every kEvery steps (a flock's step grows as it
/// gathers). Only between kParallelFrom and kChooseBelow robots with more than one worker: below,
/// a step is serial anyway; above, the workers win by far.
class SplitChooser {
 public:
  static constexpr std::int64_t kTrials = 16, kEvery = 1024;
  static constexpr std::size_t kChooseBelow = 16000;
  explicit SplitChooser(std::size_t robots);
  /// Whether step k runs on the calling thread alone.
  bool serial_at(std::int64_t k) const;
  /// Whether step k is one of the trials (whose time took() wants).
  bool trial_at(std::int64_t k) const;
  /// Step k's time [s], on the split serial_at(k) said.
  void took(std::int64_t k, double seconds);

 private:
  bool active_;
  bool serial_ = false;  // the choice so far: the workers until timed
  double serial_time_ = 0.0, workers_time_ = 0.0;
};

}  // namespace swarmbox
