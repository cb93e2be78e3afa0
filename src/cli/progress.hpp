#pragma once
// A progress bar on stderr for runs longer than a second, only when stderr is a terminal.
#include <chrono>
#include <cstdint>

namespace swarmbox::cli {

class ProgressBar {
 public:
  ProgressBar(std::int64_t total_steps, bool enabled);
  ~ProgressBar();  // erases the bar
  void update(std::int64_t step);

 private:
  using Clock = std::chrono::steady_clock;
  std::int64_t total_;
  bool enabled_, shown_ = false;
  Clock::time_point start_, last_draw_;
};

}  // namespace swarmbox::cli
