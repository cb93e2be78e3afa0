// Runs split over the worker threads give the same bytes whatever their number: the pair
// searches join their parts in order and every robot's control is a sum in its own row's order.
#include <doctest/doctest.h>

#include <cstdlib>
#include <thread>
#include <vector>

#include "support.hpp"
#include "swarmbox/sim/parallel.hpp"
#include "swarmbox/sim/serial_scope.hpp"

using namespace swarmbox::testing;

namespace fs = std::filesystem;

namespace {

// A flock big enough to be split (uniform random starts, overlaps and all), with a collision
// check at a scale of its own and a network of 1.7 m.
const std::string kUniformFlock = uniform_flock_yaml(6000, 77, "euler", 11, 0.01, 0.3);

std::string run_with_threads(const fs::path& dir, const fs::path& world, int threads) {
  const fs::path out = dir / ("out" + std::to_string(threads));
  const std::string command = "SWARMBOX_THREADS=" + std::to_string(threads) + " " SWARMBOX_BINARY " run " +
                              world.string() + " --out " + out.string() + " -q --no-plots --every 10 --format csv,hdf5 > /dev/null";
  REQUIRE(std::system(command.c_str()) == 0);
  return read_text(out / "trajectory.csv") + read_text(out / "trajectory.h5") + read_text(out / "summary.json");
}

}  // namespace

TEST_CASE("a run gives the same bytes on 1, 2 and 3 worker threads") {
  ScratchFolder dir("threads");
  const fs::path world = dir.path() / "flock.yaml";
  write_text(world, kUniformFlock);
  const std::string one = run_with_threads(dir.path(), world, 1);
  CHECK(one.size() > 1'000'000);
  CHECK(run_with_threads(dir.path(), world, 2) == one);
  CHECK(run_with_threads(dir.path(), world, 3) == one);
}

TEST_CASE("a barrier-filtered swarm over a lossy, delayed, noisy network gives the same bytes on 1, 2 and 3 threads") {
  ScratchFolder dir("threads_barrier");
  const fs::path world = dir.path() / "swap.yaml";
  write_text(world, R"(# 2,500 robots swap across a crowd through the barrier
seed: 9
time: {dt: 0.033, duration: 0.5}
physics: euler
arena: {x: [-30, 30], y: [-30, 30]}
robots:
  - model: single_integrator
    radius: 0.02
    count: 2500
    position: {lattice: {min: [-10, -10], max: [10, 10], jitter: 0.5}}
controller: {type: consensus, gain: 0.2}
network: {type: radius, rho: 1.0, dropout: 0.2, delay: 2}
sensing: {position_noise: 0.01}
safety: {barrier: {gain: 100, safety_radius: 0.3, magnitude_limit: 0.2, boundary: true}}
)");
  const std::string one = run_with_threads(dir.path(), world, 1);
  CHECK(run_with_threads(dir.path(), world, 2) == one);
  CHECK(run_with_threads(dir.path(), world, 3) == one);
}

TEST_CASE("a video is the same bytes on 1 and 3 worker threads, and from one run to the next") {
  // the encoder's own threads are fixed (video.cpp), not the machine's: x264's frame threads give
  // the same stream for the same count
  ScratchFolder dir("threads_video");
  const fs::path world = dir.path() / "flock.yaml";
  write_text(world, kUniformFlock);
  auto video = [&](int threads, const std::string& name) {
    const fs::path out = dir.path() / name;
    const std::string command = "SWARMBOX_THREADS=" + std::to_string(threads) + " " SWARMBOX_BINARY " run " +
                                world.string() + " --out " + out.string() +
                                " -q --no-plots --video --set 'robots[0].count=1500' --set time.duration=1 > /dev/null";
    REQUIRE(std::system(command.c_str()) == 0);
    return read_text(out / "video.mp4");
  };
  const std::string one = video(1, "a");
  CHECK(one.size() > 10'000);
  CHECK(video(3, "b") == one);
  CHECK(video(3, "c") == one);
}

TEST_CASE("a serial scope runs every chunk on the calling thread, and a run keeps whichever split its trial steps timed faster") {
  using namespace swarmbox;
  {
    const SerialScope alone;
    std::vector<std::thread::id> ran(4);
    run_chunks(ran.size(), [&](std::size_t c) { ran[c] = std::this_thread::get_id(); });
    for (const std::thread::id& id : ran) CHECK(id == std::this_thread::get_id());
  }
  const auto trials = [](const SplitChooser& c, std::int64_t from, std::int64_t to) {
    int n = 0;
    for (std::int64_t k = from; k < to; ++k) n += c.trial_at(k);
    return n;
  };
  SplitChooser small(500), large(20000), chooser(5000);
  CHECK(trials(small, 0, 3000) == 0);
  CHECK(trials(large, 0, 3000) == 0);
  CHECK_FALSE(large.serial_at(100));
  if (worker_threads() == 1) {
    CHECK(trials(chooser, 0, 3000) == 0);
    return;
  }
  CHECK(trials(chooser, 0, SplitChooser::kEvery) == SplitChooser::kTrials);
  CHECK_FALSE(chooser.serial_at(1));  // the workers until timed
  // the serial trials faster: the steps after them alone
  for (std::int64_t k = 2; k < 2 + SplitChooser::kTrials; ++k) {
    CHECK(chooser.serial_at(k) == (k >= 2 + SplitChooser::kTrials / 2));  // the workers' half first
    chooser.took(k, chooser.serial_at(k) ? 1e-4 : 2e-4);
  }
  CHECK(chooser.serial_at(2 + SplitChooser::kTrials));
  CHECK(chooser.serial_at(SplitChooser::kEvery - 1));
  // timed again a period on, the workers faster: back to them
  for (std::int64_t k = SplitChooser::kEvery + 2; k < SplitChooser::kEvery + 2 + SplitChooser::kTrials; ++k)
    chooser.took(k, chooser.serial_at(k) ? 3e-4 : 1e-4);
  CHECK_FALSE(chooser.serial_at(SplitChooser::kEvery + 2 + SplitChooser::kTrials));
}
