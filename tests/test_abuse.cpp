// Inputs an unkind user writes: swarms that cannot fit, videos without end, huge or deep files,
// indices past any list, and folders that cannot be written. Each is refused up front with a
// message that says what to change, and nothing is written.
#include <doctest/doctest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>

#include "support.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/sim/record.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

double seconds_of(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_CASE("a swarm too big for the memory is refused at its count, without generating it") {
  Outcome o;
  const double seconds = seconds_of([&] {
    o = swarmbox_cli({"check", world_path("flocking_swarm_10000.yaml"), "--set", "robots[0].count=100000000"});
  });
  CHECK(o.status == cli::kBadInput);
  CHECK(o.err.find("robots[0].count: 100000000 robots need about 500 GB to run") != std::string::npos);
  CHECK(o.err.find("--max-memory") != std::string::npos);
  CHECK(seconds < 5.0);  // 15.7 GB and 54 s when the robots were generated first
  // the limit is the user's to set
  CHECK(swarmbox_cli({"check", world_path("flocking_swarm_10000.yaml"), "--max-memory", "10M"}).status ==
        cli::kBadInput);
  CHECK(swarmbox_cli({"check", world_path("flocking_swarm_10000.yaml"), "--max-memory", "8G"}).status == cli::kOk);
  CHECK(swarmbox_cli({"check", world_path("flocking_swarm_10000.yaml"), "--max-memory", "lots"}).status ==
        cli::kBadInput);
}

TEST_CASE("a run whose estimate passes the memory limit is refused before anything is written") {
  ScratchFolder dir("abuse-memory");
  const Outcome o =
      swarmbox_cli({"run", world_path("flocking_swarm_10000.yaml"), "--out", dir / "out", "--max-memory", "150M"});
  CHECK(o.status == cli::kBadInput);
  CHECK(o.err.find("this run needs about") != std::string::npos);
  CHECK(listing(dir.path()).empty());
}

TEST_CASE("a video without end is refused, never an out-of-memory kill or an overflow") {
  ScratchFolder dir("abuse-video");
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--speed", "1e-20", "--frames"},
                                                {"--speed", "1e-9"},
                                                {"--set", "time.duration=1e12", "--set", "time.dt=1"}}) {
    std::vector<std::string> args{"run",    world_path("unicycle_point_obstacle.yaml"), "--out", dir / "out", "-q",
                                  "--video"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome o = swarmbox_cli(args);
    CAPTURE(o.err);
    CHECK(o.status == cli::kBadInput);
    CHECK(o.err.find("video frames") != std::string::npos);
    CHECK(listing(dir.path()).empty());
  }
  // the library refuses the same, whoever asks
  CHECK_THROWS_AS(FrameRecord(lab_world("unicycle_point_obstacle.yaml"), 30.0, 1e-20), std::invalid_argument);
}

TEST_CASE("a mapping of 50,000 keys is read in linear time") {
  ScratchFolder dir("abuse-keys");
  std::string yaml =
      "name: many keys\ntime: {dt: 0.1, duration: 1}\nrobots:\n  - {model: unicycle, position: [0, 0]}\n"
      "controller: {type: potential_field, goal: [1, 1]}\nview:\n";
  for (int k = 0; k < 50000; ++k) yaml += "  k" + std::to_string(k) + ": " + std::to_string(k) + "\n";
  write_text(dir.path() / "keys.yaml", yaml);
  Outcome o;
  const double seconds = seconds_of([&] { o = swarmbox_cli({"check", dir / "keys.yaml"}); });
  CHECK(o.status == cli::kBadInput);  // unknown keys, found and reported
  CHECK(o.err.find("view.min: missing required key") != std::string::npos);
  CHECK(seconds < 5.0);  // 27.6 s when duplicates were searched pairwise
}

TEST_CASE("messages say what is wrong and what to change") {
  ScratchFolder dir("abuse-messages");
  const std::string world = world_path("consensus_graph_path.yaml");
  const Outcome index = swarmbox_cli({"check", world, "--set", "robots[99999999999999999999999].x=1"});
  CHECK(index.status == cli::kBadInput);
  CHECK(index.err.find("list index 99999999999999999999999 is out of any list's range") != std::string::npos);

  const Outcome every = swarmbox_cli({"run", world, "--every", "0"});
  CHECK(every.status == cli::kBadInput);
  CHECK(every.err.find("--every: must be a whole number ≥ 1, got 0") != std::string::npos);
  CHECK(every.err.size() < 200);  // not the range of a double
  CHECK(swarmbox_cli({"run", world, "--speed", "0"}).err.find("must be a number > 0") != std::string::npos);
  CHECK(swarmbox_cli({"run", world, "--fps", "1000"}).err.find("≤ 240") != std::string::npos);

  std::string deep = "name: deep\ntime: {dt: 0.1, duration: 1}\nrobots: []\nview: ";
  deep += std::string(600, '[') + std::string(600, ']') + "\n";
  write_text(dir.path() / "deep.yaml", deep);
  const Outcome nested = swarmbox_cli({"check", dir / "deep.yaml"});
  CHECK(nested.status == cli::kBadInput);
  CHECK(nested.err.find("levels deep") != std::string::npos);

  // an output folder that cannot be written names itself and the reason
  fs::create_directories(dir.path() / "locked");
  fs::permissions(dir.path() / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  const Outcome unwritable = swarmbox_cli({"run", world, "--out", dir / "locked/out", "-q"});
  fs::permissions(dir.path() / "locked", fs::perms::owner_all);
  if (::geteuid() != 0) {  // root writes anywhere
    CHECK(unwritable.status == cli::kFailure);
    CHECK(unwritable.err.find("for the output folder " + (dir / "locked/out")) != std::string::npos);
    CHECK(unwritable.err.find("Permission denied") != std::string::npos);
  }
  const Outcome proc = swarmbox_cli({"run", world, "--out", "/proc/swarmbox-out", "-q"});
  CHECK(proc.status == cli::kFailure);
  CHECK(proc.err.find("for the output folder /proc/swarmbox-out") != std::string::npos);
}

TEST_CASE("a thinned trajectory says so in words") {
  World world = lab_world("single_integrator_point_obstacle.yaml");
  world.robots.resize(4000);  // 4000 robots × 3001 states: over the 10 million rows
  CHECK(csv_stride_note(world, 0) == "trajectory.csv records one step in 2 (4000 robots); --every 1 records them all");
  CHECK(csv_stride_note(world, 1).empty());
  world.robots.resize(1);
  CHECK(csv_stride_note(world, 0).empty());
}

TEST_CASE("a full disk names the output folder and the reason, and the previous run survives") {
  ScratchFolder dir("abuse-full");
  const fs::path tiny = dir.path() / "tiny";
  SmallDisk disk(tiny, "400k");  // root only: elsewhere the test says so and stops
  if (!disk.mounted()) {
    MESSAGE("cannot mount a small tmpfs here: the full-disk case is not exercised");
    return;
  }
  const std::string world = world_path("consensus_graph_path.yaml");
  const std::string out = (tiny / "out").string();
  const Outcome first = swarmbox_cli({"run", world, "--out", out, "-q", "--no-plots", "--every", "100"});
  const auto before = read_text(tiny / "out" / "summary.json");
  const Outcome full = swarmbox_cli({"run", world, "--out", out, "-q"});  // the figures do not fit
  const auto after = read_text(tiny / "out" / "summary.json");
  const std::vector<std::string> files = listing(tiny);
  CHECK(disk.unmount());
  CHECK(first.status == cli::kOk);
  CHECK(full.status == cli::kFailure);
  CHECK(full.err.find("cannot write the outputs into " + out) != std::string::npos);
  CHECK(full.err.find("No space left on device") != std::string::npos);
  CHECK(full.err.find(".tmp-") == std::string::npos);  // files named where they were going
  CHECK(before == after);
  CHECK(files == std::vector<std::string>{"out"});
}

TEST_CASE("a video or frames that fill the disk stop the run with the reason, rather than hang it") {
  // an encoder that failed mid-video stopped taking frames, and the renderer then waited for room in
  // its queue for ever
  for (const std::string pictures : {"--video", "--frames"}) {
    CAPTURE(pictures);
    ScratchFolder dir("abuse-full-pictures");
    const fs::path tiny = dir.path() / "tiny";
    SmallDisk disk(tiny, "300k");
    if (!disk.mounted()) {
      MESSAGE("cannot mount a small tmpfs here: the full-disk case is not exercised");
      return;
    }
    const std::string out = (tiny / "out").string();
    const Outcome full = swarmbox_cli(
        {"run", world_path("consensus_graph_path.yaml"), pictures, "--no-plots", "--every", "100", "--out", out, "-q"});
    const std::vector<std::string> files = listing(tiny);
    CHECK(disk.unmount());
    CHECK(full.status == cli::kFailure);
    CHECK(full.err.find("cannot write the outputs into " + out) != std::string::npos);
    CHECK(full.err.find("No space left on device") != std::string::npos);
    CHECK(files.empty());  // nothing half-written left behind
  }
}

TEST_CASE("an over-packed crowd is warned about up front, by check and by run, with its packing fraction") {
  const std::string crowd = world_path("swarm_navigation.yaml");
  const std::vector<std::string> packed = {"--set", "robots[0].count=20000", "--set", "time.duration=0.02"};
  std::vector<std::string> check = {"check", crowd};
  check.insert(check.end(), packed.begin(), packed.end());
  const Outcome checked = swarmbox_cli(check);
  CHECK(checked.status == cli::kOk);
  CHECK(checked.err.find("warning: robots[0]: 20000 bodies cover 2.73× the 10.3 × 50.3 m they start in") !=
        std::string::npos);
  ScratchFolder dir("abuse-crowd");
  std::vector<std::string> run = {"run", crowd, "--out", (dir.path() / "o").string(), "--no-plots"};
  run.insert(run.end(), packed.begin(), packed.end());
  const Outcome ran = swarmbox_cli(run);
  CHECK(ran.status == cli::kOk);
  CHECK(ran.err.find("packing fraction 2.73") != std::string::npos);
  CHECK(ran.err.find("packing fraction") == ran.err.rfind("packing fraction"));  // said once, not again at the end
  CHECK(read_text(dir.path() / "o" / "summary.json").find("packing fraction 2.73") != std::string::npos);
  // the world as written (1,000 robots) fits: no warning
  CHECK(swarmbox_cli({"check", crowd}).err.find("packing") == std::string::npos);
}
