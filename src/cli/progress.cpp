#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace swarmbox::cli {

ProgressBar::ProgressBar(std::int64_t total_steps, bool enabled)
    : total_(total_steps), enabled_(enabled && ::isatty(STDERR_FILENO)), start_(Clock::now()), last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  if (shown_) std::fprintf(stderr, "\r\033[K");
}

void ProgressBar::update(std::int64_t step) {
  // reading the clock is cheap, but not free: look every 64 steps
  if (!enabled_ || (step & 63) != 0) return;
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 1.0 || now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  shown_ = true;
  const double fraction = total_ > 0 ? static_cast<double>(step) / static_cast<double>(total_) : 1.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = '\0';
  const double remaining = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r[%s] %3.0f%%  step %lld/%lld  %.0f s left\033[K", bar, 100.0 * fraction,
               static_cast<long long>(step), static_cast<long long>(total_), remaining);
  std::fflush(stderr);
}

}  // namespace swarmbox::cli
