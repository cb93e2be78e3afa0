// An interrupted run (SIGINT) stops cleanly: exit status 130 and no file left behind, temporary or
// final. This drives the real swarmbox executable, since signals are process-wide.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "support.hpp"

using namespace swarmbox::testing;
namespace fs = std::filesystem;

TEST_CASE("an interrupted run exits with status 130 and leaves no file behind") {
  ScratchFolder dir("interrupt");
  // about 10^9 steps: minutes of work, so the signal always arrives mid-run
  write_text(dir.path() / "long.yaml", R"(name: long
time: {dt: 0.001, duration: 1000000}
physics: euler
robots:
  - {model: single_integrator, position: [2, 1]}
controller: {type: potential_field, goal: [6, 6], beta: 0}
)");
  const std::string world = dir / "long.yaml", out = dir / "out", spool = dir / "tmp";
  fs::create_directories(spool);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    setenv("TMPDIR", spool.c_str(), 1);  // where the trajectory is spooled while the run goes
    execl(SWARMBOX_BINARY, "swarmbox", "run", world.c_str(), "--out", out.c_str(), "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // wait until the run has begun (it makes its output folder first), then well into it
  for (int i = 0; i < 1000 && !fs::exists(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  CHECK(fs::exists(out));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(child, SIGINT);
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK(fs::is_empty(spool));  // the spool has no name: nothing to leave behind
  CHECK_FALSE(fs::exists(fs::path(out) / "trajectory.csv"));
  CHECK_FALSE(fs::exists(fs::path(out) / "summary.json"));
  CHECK_FALSE(fs::exists(out));  // the run made the folder, and removes it empty
}
