#pragma once
// Shared test helpers: paths to the project's worlds, recording observers, scratch folders.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "swarmbox/io/world_loader.hpp"
#include "swarmbox/simulation.hpp"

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

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

}  // namespace swarmbox::testing
