#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace swarmbox::cli {
namespace {

// a terminal's bar is redrawn at most this often; a log gets a line at most this often per phase
constexpr auto kRedraw = std::chrono::milliseconds(100);
constexpr auto kLogLine = std::chrono::seconds(5);
constexpr double kQuietStart = 1.0;  // seconds before anything is shown: short commands stay silent

}  // namespace

Progress::Progress(bool quiet) : Progress(quiet, ::isatty(STDERR_FILENO) ? Mode::terminal : Mode::lines) {}

Progress::Progress(bool quiet, Mode mode)
    : mode_(quiet ? Mode::off : mode), start_(Clock::now()), phase_start_(start_), last_draw_(start_) {}

Progress::~Progress() { clear(); }

void Progress::clear() {
  if (shown_ && mode_ == Mode::terminal) std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  shown_ = false;
}

void Progress::update(std::int64_t step, std::int64_t total) {
  // reading the clock is cheap, but not free: look every 64 steps
  if (mode_ == Mode::off || ((step & 63) != 0 && step != total)) return;
  show("stepping", static_cast<double>(step), static_cast<double>(total));
}

void Progress::progress(const char* phase, std::size_t done, std::size_t total) {
  if (mode_ == Mode::off) return;
  show(phase, static_cast<double>(done), static_cast<double>(total));
}

void Progress::show(const char* phase, double done, double total) {
  const auto now = Clock::now();
  const bool new_phase = phase_ != phase;
  if (new_phase) {
    phase_ = phase;
    ended_.clear();
    phase_start_ = now;
  }
  if (std::chrono::duration<double>(now - start_).count() < kQuietStart) return;
  // a phase's end is always shown, once: the last line says it got there, not "0/1 (0%)"
  const bool ends = total > 0 && done >= total && ended_ != phase_;
  if (ends) ended_ = phase_;
  if (!ends && (mode_ == Mode::terminal ? now - last_draw_ < kRedraw : !new_phase && now - last_draw_ < kLogLine))
    return;
  last_draw_ = now;
  const double fraction = total > 0 ? std::min(1.0, done / total) : 1.0;
  const double elapsed = std::chrono::duration<double>(now - phase_start_).count();
  // the phase's own pace: its first moments say nothing yet
  const bool estimate = fraction > 0.0 && elapsed > 0.5;
  const double left = estimate ? elapsed * (1.0 - fraction) / fraction : 0.0;
  char eta[32] = "";
  if (estimate && fraction < 1.0) std::snprintf(eta, sizeof eta, ", %.0f s left", left);
  if (mode_ == Mode::terminal) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r%-8s [%s] %3.0f%%  %.0f/%.0f%s\033[K", phase, bar, 100.0 * fraction, done, total, eta);
  } else {
    std::fprintf(stderr, "%s: %.0f/%.0f (%.0f%%%s)\n", phase, done, total, 100.0 * fraction, eta);
  }
  std::fflush(stderr);
  shown_ = true;
}

}  // namespace swarmbox::cli
