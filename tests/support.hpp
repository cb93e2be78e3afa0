#pragma once
// Shared test helpers: paths to the project's worlds, recording observers, scratch folders.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <optional>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world_files/world_loader.hpp"

namespace swarmbox::testing {

inline std::string world_path(const std::string& file) {
  return std::string(SWARMBOX_SOURCE_DIR) + "/worlds/" + file;
}

inline World lab_world(const std::string& file, const std::vector<Override>& overrides = {}) {
  return load_world(world_path(file), overrides);
}

/// The lab's navigation worlds that must run contact-free.
inline const std::vector<std::string> kContactFreeNavigationWorlds = {
    "single_integrator_point_obstacle.yaml",  "unicycle_point_obstacle.yaml",
    "unicycle_point_obstacle_backwards.yaml", "unicycle_strong_repulsion.yaml",
    "unicycle_circular_obstacle.yaml",        "unicycle_two_obstacles.yaml"};

/// The error a world (as YAML text, named t.yaml) raises; fails the test when it loads.
inline WorldError world_error_of(const std::string& yaml, const std::vector<Override>& overrides = {}) {
  try {
    world_from_yaml(yaml, "t.yaml", overrides);
  } catch (const WorldError& e) {
    return e;
  }
  FAIL("the world loaded, but should not have");
  return WorldError("", "", "");
}

/// Keeps every state of a run.
struct StateLog : StepObserver {
  std::vector<State> states;
  std::vector<Controls> controls;
  void observe(const State& s, const Controls& u) override {
    states.push_back(s);
    controls.push_back(u);
  }
};

inline RunResult run_logged(const World& world, StateLog& log) {
  RunOptions options;
  options.observers.push_back(&log);
  return simulate(world, options);
}

/// A flock of double integrators from uniform random starts over a side × side square (overlaps
/// and all), on a 1.7 m radius network, the lab's R1 + R2 + R3 law: the walked path at scale.
inline std::string uniform_flock_yaml(int count, double side, const std::string& physics, int seed, double dt,
                                      double duration) {
  std::ostringstream w;
  w << "name: uniform flock\nseed: " << seed << "\nphysics: " << physics << "\ntime: {dt: " << dt
    << ", duration: " << duration << "}\n"
    << "robots:\n  - model: double_integrator\n    radius: 0.1\n    count: " << count
    << "\n    position: {uniform: {min: [0, 0], max: [" << side << ", " << side << "]}}\n"
    << "    velocity: {normal: {mean: [1, 0.3], std: 0.5}}\n"
    << "network: {type: radius, rho: 1.7}\n"
    << "controller: {type: flocking, alpha: 0.5, beta: 0.05, gamma: 0.1, separation: {kind: power, n: 1}}\n";
  return w.str();
}

/// A fresh, empty folder under the system's temporary directory, removed afterwards.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name) {
    path_ = std::filesystem::temp_directory_path() / ("swarmbox-test-" + name);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// A small file system of its own at `where` (a tmpfs of `size`, such as "300k") for the full-disk
/// cases; only root can mount one, so mounted() says whether it is there. Unmounted by unmount() or
/// at the end.
class SmallDisk {
 public:
  SmallDisk(const std::filesystem::path& where, const std::string& size) : where_(where) {
    std::filesystem::create_directories(where_);
    mounted_ =
        std::system(("mount -t tmpfs -o size=" + size + " tmpfs " + where_.string() + " 2>/dev/null").c_str()) == 0;
  }
  ~SmallDisk() { unmount(); }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  bool mounted() const { return mounted_; }
  bool unmount() {
    if (!mounted_) return true;
    mounted_ = false;
    return std::system(("umount " + where_.string()).c_str()) == 0;
  }

 private:
  std::filesystem::path where_;
  bool mounted_ = false;
};

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

/// The outcome of a command line run in-process.
struct Outcome {
  int status;
  std::string out, err;
};

// Runs `swarmbox ARGS...` and captures what it prints.
inline Outcome swarmbox_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "swarmbox");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  const int status = cli::run_cli(static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  return {status, out.str(), err.str()};
}

/// Whether `part` occurs in `text`.
inline bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Anything in the folder, temporary files included.
inline std::vector<std::string> listing(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  if (!std::filesystem::exists(folder)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// What the swarmbox program itself did (a crash, a signal or an exit handler needs the program).
struct Ran {
  int status = -1;  // exit status; -1 when killed by a signal
  int signal = 0;   // the signal that killed it
  std::string out, err;
};

// Runs the swarmbox program itself (what a plugin's crash or a signal needs), output captured.
inline Ran run_program(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    // under AddressSanitizer (scripts/sanitize.sh) the program's own crash handler is let in, as it
    // is in every other build
    const char* asan = std::getenv("ASAN_OPTIONS");
    setenv("ASAN_OPTIONS", (std::string(asan ? asan : "") + ":allow_user_segv_handler=1").c_str(), 1);
    std::vector<const char*> argv{"swarmbox"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    execv(SWARMBOX_BINARY, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  Ran r;
  if (WIFEXITED(status)) r.status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

/// An environment variable set for a scope, and restored after it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace swarmbox::testing
