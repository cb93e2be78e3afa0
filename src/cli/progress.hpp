#pragma once
// Progress on stderr for commands longer than a second, through every phase (stepping, figures,
// frames, video, a sweep's runs): a bar redrawn in place with an ETA on a terminal; plain lines
// now and then (no carriage returns, no escape codes) when stderr is a file or a pipe; nothing
// with --quiet.
#include <chrono>
#include <cstdint>
#include <string>

#include "swarmbox/cancel.hpp"

namespace swarmbox::cli {

class Progress final : public ProgressSink {
 public:
  enum class Mode { off, terminal, lines };
  /// off when quiet; terminal when stderr is one; lines otherwise.
  explicit Progress(bool quiet);
  Progress(bool quiet, Mode mode);  // for tests
  ~Progress() override;             // erases the terminal's bar
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Stepping: step k of total.
  void update(std::int64_t step, std::int64_t total);
  void progress(const char* phase, std::size_t done, std::size_t total) override;
  /// Erases the bar now (before printing something else on a terminal).
  void clear();

 private:
  using Clock = std::chrono::steady_clock;
  void show(const char* phase, double done, double total);
  Mode mode_;
  bool shown_ = false;
  std::string phase_;
  std::string ended_;  // the phase whose end was last shown
  Clock::time_point start_, phase_start_, last_draw_;
};

}  // namespace swarmbox::cli
