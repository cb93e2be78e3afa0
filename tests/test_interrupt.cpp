// A signal at any phase of a run — stepping, figures, frames, video — stops it cleanly: exit status
// 128 + the signal, no temporary file or folder left, and the output folder exactly as the previous
// run left it. This drives the real swarmbox executable, since signals are process-wide.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <map>
#include <thread>

#include "support.hpp"

using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

const char* kLong = R"(name: long
time: {dt: 0.001, duration: 1000000}
physics: euler
robots:
  - {model: single_integrator, position: [2, 1]}
controller: {type: potential_field, goal: [6, 6], beta: 0}
)";

// Every file under the folder with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  if (!fs::exists(folder)) return files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files[fs::relative(e.path(), folder).string()] = read_text(e.path());
  return files;
}

struct Interrupted {
  int status = -1;             // exit status, -1 when it did not exit normally
  double seconds_to_exit = 0;  // from the signal
};

// Starts `swarmbox run ARGS --out OUT` with TMPDIR=spool, waits until `ready(pid)`, sends `signal`.
Interrupted interrupt_run(const std::vector<std::string>& args, const fs::path& spool,
                          const std::function<bool(pid_t)>& ready, int signal) {
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    setenv("TMPDIR", spool.c_str(), 1);
    std::vector<const char*> argv{"swarmbox", "run"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    argv.push_back("--quiet");
    argv.push_back(nullptr);
    execv(SWARMBOX_BINARY, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  for (int i = 0; i < 6000 && !ready(child); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  CHECK(ready(child));
  const auto sent = std::chrono::steady_clock::now();
  kill(child, signal);
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  Interrupted r;
  r.seconds_to_exit = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  if (WIFEXITED(status)) r.status = WEXITSTATUS(status);
  return r;
}

fs::path temporary_of(const fs::path& out, pid_t pid) {
  return out.parent_path() / ("." + out.filename().string() + ".tmp-" + std::to_string(pid));
}

}  // namespace

TEST_CASE("an interrupted run exits with 128 + the signal and leaves no file behind") {
  ScratchFolder dir("interrupt");
  write_text(dir.path() / "long.yaml", kLong);
  const fs::path out = dir.path() / "out", spool = dir.path() / "tmp";
  fs::create_directories(spool);
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    CAPTURE(signal);
    const Interrupted r = interrupt_run(
        {dir / "long.yaml", "--out", out.string()}, spool,
        [&](pid_t pid) {
          // well into the stepping: its temporary folder is open
          if (!fs::exists(temporary_of(out, pid))) return false;
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
          return true;
        },
        signal);
    CHECK(r.status == 128 + signal);
    CHECK(r.seconds_to_exit < 5.0);
    CHECK(fs::is_empty(spool));  // the trajectory spool has no name: nothing to leave behind
    CHECK_FALSE(fs::exists(out));
    CHECK(listing(dir.path()) == std::vector<std::string>{"long.yaml", "tmp"});  // no lock, no temporary folder
  }
}

TEST_CASE("a signal while figures, frames or video are written leaves the previous run untouched") {
  ScratchFolder dir("interrupt-pictures");
  const fs::path out = dir.path() / "out", spool = dir.path() / "tmp";
  fs::create_directories(spool);
  const std::string world = world_path("flocking_swarm_1000.yaml");
  // the previous run, whose outputs must survive
  REQUIRE(swarmbox_cli({"run", world_path("consensus_graph_path.yaml"), "--out", out.string(), "-q"}).status == 0);
  const auto before = snapshot(out);
  REQUIRE(before.count("summary.json") == 1);

  struct Phase {
    const char* name;
    std::vector<std::string> options;
    std::string file;  // appears in the temporary folder once the phase runs
    int signal;
  };
  const std::vector<Phase> phases = {
      {"figures", {"--set", "time.duration=6"}, "trajectories.png", SIGINT},
      {"frames", {"--set", "time.duration=30", "--frames", "--no-plots"}, ".frames.tmp-", SIGHUP},
      {"video", {"--set", "time.duration=30", "--video", "--no-plots"}, ".video.mp4.tmp-", SIGTERM},
  };
  for (const Phase& phase : phases) {
    CAPTURE(phase.name);
    std::vector<std::string> args{world, "--out", out.string(), "--every", "100"};
    args.insert(args.end(), phase.options.begin(), phase.options.end());
    const Interrupted r = interrupt_run(
        args, spool,
        [&](pid_t pid) {
          const fs::path temporary = temporary_of(out, pid);
          const std::string wanted = phase.file.back() == '-' ? phase.file + std::to_string(pid) : phase.file;
          return fs::exists(temporary / wanted);
        },
        phase.signal);
    CHECK(r.status == 128 + phase.signal);
    CHECK(r.seconds_to_exit < 5.0);
    CHECK(snapshot(out) == before);
    CHECK(listing(dir.path()) == std::vector<std::string>{"out", "tmp"});
    CHECK(fs::is_empty(spool));
  }
}

TEST_CASE("a second run into a folder in use fails at once and a killed run's leftovers are cleared") {
  ScratchFolder dir("interrupt-busy");
  write_text(dir.path() / "long.yaml", kLong);
  const fs::path out = dir.path() / "out", spool = dir.path() / "tmp";
  fs::create_directories(spool);
  const pid_t first = fork();
  REQUIRE(first >= 0);
  if (first == 0) {
    setenv("TMPDIR", spool.c_str(), 1);
    execl(SWARMBOX_BINARY, "swarmbox", "run", (dir / "long.yaml").c_str(), "--out", out.c_str(), "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 1000 && !fs::exists(temporary_of(out, first)); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // the second run is refused while the first holds the folder
  const Outcome second = swarmbox_cli({"run", world_path("consensus_graph_path.yaml"), "--out", out.string(), "-q"});
  CHECK(second.status == 2);
  CHECK(second.err.find("another swarmbox run (pid " + std::to_string(first) + ") is writing") != std::string::npos);
  // SIGKILL: nothing runs on the way out, so its temporary folder stays behind ...
  kill(first, SIGKILL);
  int status = 0;
  REQUIRE(waitpid(first, &status, 0) == first);
  CHECK(fs::exists(temporary_of(out, first)));
  // ... until the next run into that folder removes it, and says so
  const Outcome next = swarmbox_cli({"run", world_path("consensus_graph_path.yaml"), "--out", out.string()});
  CHECK(next.status == 0);
  CHECK(next.err.find("left by an interrupted run") != std::string::npos);
  CHECK(listing(dir.path()) == std::vector<std::string>{"long.yaml", "out", "tmp"});
  CHECK(fs::exists(out / "summary.json"));
}

TEST_CASE("a folder that is not a swarmbox run's is never replaced") {
  ScratchFolder dir("interrupt-foreign");
  fs::create_directories(dir.path() / "mine");
  write_text(dir.path() / "mine" / "thesis.tex", "precious");
  const Outcome o = swarmbox_cli({"run", world_path("consensus_graph_path.yaml"), "--out", dir / "mine", "-q"});
  CHECK(o.status == 2);
  CHECK(o.err.find("files that swarmbox did not mark as its output") != std::string::npos);
  CHECK(read_text(dir.path() / "mine" / "thesis.tex") == "precious");
  // a link to nowhere names itself
  fs::create_symlink(dir.path() / "nowhere", dir.path() / "dangling");
  const Outcome link = swarmbox_cli({"run", world_path("consensus_graph_path.yaml"), "--out", dir / "dangling", "-q"});
  CHECK(link.status == 2);
  CHECK(link.err.find("symbolic link to nothing") != std::string::npos);
}
