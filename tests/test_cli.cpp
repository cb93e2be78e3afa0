// The command line end to end, in-process: outputs, --every, --set, exit statuses, atomic writes,
// and byte-identical reruns.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

#include "progress.hpp"
#include "support.hpp"
#include "swarmbox/outputs/trajectory_csv.hpp"
#include "swarmbox/version.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

const std::string kBlowUp = R"(name: unstable step
time: {dt: 3, duration: 9000}
physics: euler
robots:
  - {model: single_integrator, position: [1, 1]}
controller: {type: potential_field, goal: [0, 0], beta: 0}
)";

}  // namespace

TEST_CASE("run writes trajectory.csv and summary.json with the documented layout") {
  ScratchFolder dir("run");
  const Outcome o = swarmbox_cli({"run", world_path("unicycle_point_obstacle.yaml"), "--out", dir / "out"});
  REQUIRE(o.status == cli::kOk);
  CHECK(listing(dir.path() / "out") == std::vector<std::string>{".swarmbox-folder", "field.png", "positions.png", "report.html",
                                                                "robots.csv", "summary.json", "trajectories.png",
                                                                "trajectory.csv", "velocities.png", "world.yaml"});
  const std::string csv = read_text(dir.path() / "out" / "trajectory.csv");
  CHECK(csv.rfind(std::string(kTrajectoryHeader) + "\n0,0,0,2,1,0.7853981633974483,1,", 0) == 0);
  CHECK(count_lines(csv) == 1 + 3001);  // header, steps 0..3000
  const auto summary = nlohmann::json::parse(read_text(dir.path() / "out" / "summary.json"));
  for (const char* key : {"world", "physics", "dt", "steps", "robots", "collisions", "min_clearance", "goal"})
    CHECK_MESSAGE(summary.contains(key), key);
  CHECK(summary["steps"] == 3000);
  CHECK(summary["collisions"]["count"] == 0);
  CHECK(summary["goal"]["reached"] == true);
  CHECK(o.out.find("no collisions") != std::string::npos);
}

TEST_CASE("--every K records every K-th step and always the last one") {
  ScratchFolder dir("every");
  REQUIRE(swarmbox_cli({"run", world_path("collision_no_repulsion.yaml"), "--out", dir / "o", "-q", "--every", "400"})
              .status == cli::kOk);
  const std::string csv = read_text(dir.path() / "o" / "trajectory.csv");
  // steps 0, 400, ..., 1200 and the last, 1500
  CHECK(count_lines(csv) == 1 + 5);
  CHECK(csv.find("\n1500,15,0,") != std::string::npos);
  CHECK(csv.find("\n1200,12,0,") != std::string::npos);
}

TEST_CASE("--set changes the run the same way editing the file would") {
  ScratchFolder dir("set");
  REQUIRE(swarmbox_cli({"run", world_path("single_integrator_point_obstacle.yaml"), "--out", dir / "o", "-q", "--set",
                        "controller.beta=0", "--set", "physics=euler"})
              .status == cli::kOk);
  const auto summary = nlohmann::json::parse(read_text(dir.path() / "o" / "summary.json"));
  CHECK(summary["physics"] == "euler");
  CHECK(summary["goal"]["final_distance"].get<double>() < 1e-3);  // no repulsion: the goal itself
  const Outcome bad =
      swarmbox_cli({"check", world_path("single_integrator_point_obstacle.yaml"), "--set", "time.dt=-1"});
  CHECK(bad.status == cli::kBadInput);
  CHECK(bad.err.find("--set time.dt=-1: time.dt: must be > 0") != std::string::npos);
}

TEST_CASE("--fail-on-collision exits with status 3 when anything touched and 0 otherwise") {
  ScratchFolder dir("fail");
  const Outcome hit = swarmbox_cli({"run", world_path("collision_no_repulsion.yaml"), "--out", dir / "hit", "-q",
                                    "--fail-on-collision", "--no-plots"});
  CHECK(hit.status == cli::kCollided);
  CHECK(hit.err.find("robot 0 and obstacle 0") != std::string::npos);
  // the outputs of a finished run are still written
  CHECK(listing(dir.path() / "hit") ==
        std::vector<std::string>{".swarmbox-folder", "report.html", "robots.csv", "summary.json", "trajectory.csv", "world.yaml"});
  CHECK(swarmbox_cli(
            {"run", world_path("unicycle_circular_obstacle.yaml"), "--out", dir / "ok", "-q", "--fail-on-collision"})
            .status == cli::kOk);
  CHECK(swarmbox_cli({"run", world_path("collision_no_repulsion.yaml"), "--out", dir / "plain", "-q"}).status ==
        cli::kOk);
}

TEST_CASE("a malformed world exits with status 2 and writes nothing") {
  ScratchFolder dir("bad");
  write_text(dir.path() / "bad.yaml",
             "name: x\ntime: {dt: 0.01, duration: 1}\nrobots: []\ncontroller: {type: potential_field, goal: [0, 0]}\n");
  const Outcome o = swarmbox_cli({"run", dir / "bad.yaml", "--out", dir / "out"});
  CHECK(o.status == cli::kBadInput);
  CHECK(o.err.find("bad.yaml:3:9: robots: must be a non-empty list") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path() / "out"));
  CHECK(swarmbox_cli({"check", dir / "bad.yaml"}).status == cli::kBadInput);
  CHECK(swarmbox_cli({"check", world_path("unicycle_two_obstacles.yaml")}).status == cli::kOk);
  CHECK(swarmbox_cli({"run"}).status == cli::kBadInput);  // usage error
  // a picture size the video cannot take is bad input too, found before anything is written
  const Outcome odd =
      swarmbox_cli({"run", world_path("unicycle_two_obstacles.yaml"), "--out", dir / "odd", "--size", "1281x720"});
  CHECK(odd.status == cli::kBadInput);
  CHECK(odd.err.find("even") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path() / "odd"));
}

TEST_CASE("a numerical blow-up names the step and robot and leaves no file behind") {
  ScratchFolder dir("blowup");
  write_text(dir.path() / "unstable.yaml", kBlowUp);
  const Outcome o = swarmbox_cli({"run", dir / "unstable.yaml", "--out", dir / "out", "-q"});
  CHECK(o.status == cli::kBlowUp);
  CHECK(o.err.find("numerical blow-up at step ") != std::string::npos);
  CHECK(o.err.find("robot 0") != std::string::npos);
  CHECK(listing(dir.path() / "out").empty());
  // a folder that existed before is left in place, without partial or temporary files
  fs::create_directories(dir.path() / "kept");
  CHECK(swarmbox_cli({"run", dir / "unstable.yaml", "--out", dir / "kept", "-q"}).status == cli::kBlowUp);
  CHECK(fs::exists(dir.path() / "kept"));
  CHECK(listing(dir.path() / "kept").empty());
}

TEST_CASE("the same world and seed give byte-identical outputs") {
  ScratchFolder dir("determinism");
  for (const char* name : {"a", "b"})
    REQUIRE(swarmbox_cli({"run", world_path("unicycle_two_obstacles.yaml"), "--out", dir / name, "-q"}).status ==
            cli::kOk);
  for (const char* file : {"trajectory.csv", "summary.json", "trajectories.png", "field.png"}) {
    CAPTURE(file);
    const std::string a = read_text(dir.path() / "a" / file), b = read_text(dir.path() / "b" / file);
    CHECK(!a.empty());
    CHECK(a == b);
  }
}

TEST_CASE("--video and --frames write a video and a folder of frames") {
  ScratchFolder dir("pictures");
  const Outcome o = swarmbox_cli({"run", world_path("unicycle_point_obstacle.yaml"), "--out", dir / "o",
                                  "--no-plots", "--video", "--frames", "--fps", "10", "--speed", "3", "--size",
                                  "320x240", "--set", "time.duration=6"});
  REQUIRE(o.status == cli::kOk);
  // 6 s at 3 s per video second and 10 frames/s: frames at t = 0, 0.3, ..., 6
  CHECK(o.out.find("wrote 21 frames") != std::string::npos);
  CHECK(o.out.find("video.mp4 (libx264)") != std::string::npos);
  CHECK(fs::file_size(dir.path() / "o" / "video.mp4") > 1000);
  CHECK(fs::exists(dir.path() / "o" / "frames" / "frame_000020.png"));
  CHECK_FALSE(fs::exists(dir.path() / "o" / "frames" / "frame_000021.png"));
  CHECK_FALSE(fs::exists(dir.path() / "o" / "trajectories.png"));
}

TEST_CASE("check prints every warning run gives that the world alone tells") {
  // all-to-all among 5 robots with k = 1: dt must stay under 2/(k·5) = 0.4 s
  const std::vector<std::string> unstable = {"--set", "time.dt=0.5", "--set", "time.duration=5"};
  std::vector<std::string> check = {"check", world_path("consensus_all_to_all_5.yaml")};
  check.insert(check.end(), unstable.begin(), unstable.end());
  const Outcome c = swarmbox_cli(check);
  REQUIRE(c.status == cli::kOk);
  INFO("check: " << c.err);
  CHECK(c.err.find("exceeds the consensus stability bound") != std::string::npos);

  ScratchFolder dir("check-warnings");
  std::vector<std::string> run = {"run", world_path("consensus_all_to_all_5.yaml"), "--out", dir / "o",
                                  "--no-plots"};
  run.insert(run.end(), unstable.begin(), unstable.end());
  const Outcome r = swarmbox_cli(run);
  INFO("run: " << r.err);
  // every warning line of the run's, word for word, check printed too
  std::istringstream lines(r.err);
  std::size_t warnings = 0;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("warning: ", 0) == 0) {
      ++warnings;
      CHECK(c.err.find(line) != std::string::npos);
    }
  CHECK(warnings >= 1);
  // a stable dt warns of nothing
  CHECK(swarmbox_cli({"check", world_path("consensus_all_to_all_5.yaml")}).err.find("warning") == std::string::npos);
}

TEST_CASE("swarmbox --version says the version, and a mistyped command gets the nearest one") {
  const Outcome version = swarmbox_cli({"--version"});
  CHECK(version.status == 0);
  CHECK(version.out == std::string("swarmbox ") + SWARMBOX_VERSION_STRING + "\n");
  const Outcome typo = swarmbox_cli({"rn", "worlds/x.yaml"});
  CHECK(typo.status == 2);
  CHECK(has(typo.err, "'rn' is not a swarmbox command (did you mean 'run'?)"));
  CHECK(has(typo.err, "test"));
  // a mistyped option, the nearest of that command's own; a negative number is a value, not one
  const Outcome option = swarmbox_cli({"run", world_path("consensus_all_to_all_5.yaml"), "--evry", "2"});
  CHECK(option.status == 2);
  CHECK(has(option.err, "unknown option '--evry' for swarmbox run (did you mean '--every'?)"));
  const Outcome jobs = swarmbox_cli({"sweep", world_path("consensus_all_to_all_5.yaml"), "--jbos", "2"});
  CHECK(has(jobs.err, "did you mean '--jobs'?"));
  // --help: the defaults and the exit statuses
  const Outcome help = swarmbox_cli({"run", "--help"});
  CHECK(has(help.out, "--format TEXT=csv"));
  CHECK(has(help.out, "--size TEXT=1280x720"));
  CHECK(has(help.out, "exit status: 0 done"));
  // the bash completion script names every command and a command's options
  const Outcome completion = swarmbox_cli({"completion", "bash"});
  CHECK(has(completion.out, "complete -o filenames -o bashdefault -F _swarmbox swarmbox"));
  CHECK(has(completion.out, "sweep) options=\"") );
  CHECK(has(completion.out, "--jobs"));
  // the citation file names the version the build says
  CHECK(has(read_text(std::string(SWARMBOX_SOURCE_DIR) + "/CITATION.cff"),
            std::string("version: ") + SWARMBOX_VERSION_STRING + "\n"));
}

TEST_CASE("-q prints errors only, without it the files, verdicts and notes") {
  ScratchFolder dir("quiet");
  const std::vector<std::string> run{"run", world_path("consensus_all_to_all_5.yaml"), "--no-plots", "--set",
                                     "time.dt=0.5"};  // past the stability bound: a warning
  auto with = [&](std::vector<std::string> extra, const std::string& out) {
    std::vector<std::string> args = run;
    args.insert(args.end(), {"--out", dir / out});
    args.insert(args.end(), extra.begin(), extra.end());
    return swarmbox_cli(args);
  };
  const Outcome loud = with({}, "loud");
  CHECK(loud.out.find("wrote ") != std::string::npos);
  CHECK(loud.err.find("warning: ") != std::string::npos);
  const Outcome quiet = with({"-q"}, "quiet");
  CHECK(quiet.status == loud.status);
  CHECK(quiet.out.empty());
  CHECK(quiet.err.empty());
  CHECK(read_text(dir.path() / "quiet" / "summary.json").size() > 100);  // the same files, said nothing of
  // an error still is said
  const Outcome bad = with({"-q", "--set", "time.dt=-1"}, "bad");
  CHECK(bad.status == cli::kBadInput);
  CHECK(bad.err.find("time.dt: must be > 0") != std::string::npos);
  // compare, like run and sweep
  const Outcome compare_loud = swarmbox_cli({"compare", dir / "loud", dir / "quiet", "--out", dir / "cmp-loud"});
  CHECK(compare_loud.status == cli::kOk);
  CHECK(compare_loud.out.find("wrote ") != std::string::npos);
  const Outcome compare_quiet = swarmbox_cli({"compare", dir / "loud", dir / "quiet", "--out", dir / "cmp", "-q"});
  CHECK(compare_quiet.status == cli::kOk);
  CHECK(compare_quiet.out.empty());
  CHECK(compare_quiet.err.empty());
  CHECK(fs::exists(dir.path() / "cmp" / "summary.json"));
}

TEST_CASE("progress goes through every phase: a bar on a terminal, plain lines in a log") {
  // the sink of the library's phases (figures, frames, video) and the stepping, in the log's form
  char* text = nullptr;
  std::size_t size = 0;
  FILE* log = open_memstream(&text, &size);
  REQUIRE(log != nullptr);
  FILE* saved = stderr;
  stderr = log;
  {
    cli::Progress progress(false, cli::Progress::Mode::lines);
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // short commands stay silent
    progress.update(64, 128);
    progress.progress("figures", 1, 9);
    progress.progress("video", 10, 300);
    progress.progress("video", 11, 300);  // within 5 s of the last line: not shown
    progress.progress("video", 300, 300);  // its end: always shown, once
    progress.progress("video", 300, 300);
  }
  stderr = saved;
  std::fclose(log);
  const std::string lines(text, size);
  std::free(text);
  CHECK(lines == "stepping: 64/128 (50%)\nfigures: 1/9 (11%)\nvideo: 10/300 (3%)\nvideo: 300/300 (100%)\n");
  CHECK(lines.find('\r') == std::string::npos);
  CHECK(lines.find('\033') == std::string::npos);
}
