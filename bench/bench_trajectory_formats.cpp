// trajectory.csv beside trajectory.h5, in the same run: both recorders observe the same states of a
// 10,000-robot flock (worlds/flocking_swarm_10000.yaml, 2 s, euler unless told), each timed while
// it records and while it writes its file; then the files' sizes.
//   build/swarmbox_bench_trajectory [robots] [physics: euler | box2d, the world's own]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "swarmbox/outputs/outputs.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world_files/world_loader.hpp"

using namespace swarmbox;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// one recorder and the time it took
struct Timed final : StepObserver {
  OutputRecorder recorder;
  double seconds = 0.0;
  Timed(const World& world, const OutputOptions& options) : recorder(world, options) {}
  void observe(const State& s, const Controls& u) override {
    const auto start = Clock::now();
    recorder.observe(s, u);
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }
};

OutputOptions only(bool csv) {
  OutputOptions o;
  o.plots = false;
  o.csv = csv;
  o.hdf5 = !csv;
  o.every = 1;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string robots = argc > 1 ? argv[1] : "10000", physics = argc > 2 ? argv[2] : "euler";
  const World world = load_world(std::string(SWARMBOX_SOURCE_DIR) + "/worlds/flocking_swarm_10000.yaml",
                                 {parse_override("physics=" + physics), parse_override("time.duration=2"),
                                  parse_override("robots[0].count=" + robots)});
  Timed csv(world, only(true)), hdf5(world, only(false));
  RunOptions options;
  options.observers = {&csv, &hdf5};
  const RunResult result = simulate(world, options);
  const fs::path folder = fs::temp_directory_path() / "swarmbox_bench_trajectory";
  fs::remove_all(folder);
  const double rows = static_cast<double>(world.robots.size()) * static_cast<double>(world.time.steps + 1);
  std::printf("%zu robots x %lld steps (%.0f robot-steps), physics %s\n", world.robots.size(),
              static_cast<long long>(world.time.steps + 1), rows, physics.c_str());
  std::printf("%-16s %12s %12s %12s %14s %10s\n", "format", "record s", "write s", "bytes", "robot-steps/s", "bytes/row");
  for (Timed* timed : {&csv, &hdf5}) {
    const bool is_csv = timed == &csv;
    const char* name = is_csv ? "trajectory.csv" : "trajectory.h5";
    const fs::path into = folder / name;
    const auto start = Clock::now();
    timed->recorder.write(into, only(is_csv), world, result);
    const double write = std::chrono::duration<double>(Clock::now() - start).count();
    const auto bytes = static_cast<double>(fs::file_size(into / name));
    std::printf("%-16s %12.3f %12.3f %12.0f %14.3g %10.1f\n", name, timed->seconds, write, bytes,
                rows / (timed->seconds + write), bytes / rows);
  }
  fs::remove_all(folder);
}
