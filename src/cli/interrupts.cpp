#include "interrupts.hpp"

#include <csignal>

namespace swarmbox::cli {
namespace {

std::atomic<bool> g_raised{false};
std::atomic<int> g_signal{0};

extern "C" void on_signal(int number) {
  // a second signal while the first is being honoured: the user insists (a law stuck in a loop of
  // its own never returns to see the flag). Die of it; the next run clears what is left.
  if (g_raised.load()) {
    ::signal(number, SIG_DFL);
    ::raise(number);
    return;
  }
  g_signal.store(number);
  g_raised.store(true);
}

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[3];

}  // namespace

InterruptGuard::InterruptGuard() {
  g_raised.store(false);
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and writes go on; the phases poll the flag
  for (int k = 0; k < 3; ++k) {
    sigaction(kSignals[k], nullptr, &g_previous[k]);
    // a signal the parent ignores stays ignored: nohup swarmbox ... & outlives its terminal
    if (g_previous[k].sa_handler == SIG_IGN) continue;
    sigaction(kSignals[k], &action, nullptr);
  }
}

InterruptGuard::~InterruptGuard() {
  for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &g_previous[k], nullptr);
}

const std::atomic<bool>* InterruptGuard::flag() {
  return &g_raised;
}

int interrupted_status() {
  const int number = g_signal.load();
  return 128 + (number > 0 ? number : SIGINT);
}

}  // namespace swarmbox::cli
