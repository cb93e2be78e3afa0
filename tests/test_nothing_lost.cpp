// Nothing lost, whatever the user does (issue 20): the surfaces added since the run's guarantees —
// compare, sweep, resume, merge, plugins — held to them. Each case names what it did on the main
// before the fix. Cases that need signals, crashes or plugins drive the real swarmbox program.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <map>
#include <thread>

#include "support.hpp"
#include "swarmbox/study/study.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

std::string plugin(const std::string& name) {
  return std::string(SWARMBOX_TEST_PLUGINS) + "/libtest_plugin_" + name + ".so";
}

// a short run of the lab's path graph, into `out`
Outcome short_run(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"run", world_path("consensus_graph_path.yaml"), "--out", out.string(), "-q",
                                "--no-plots", "--set", "time.duration=0.5"};
  args.insert(args.end(), extra.begin(), extra.end());
  return swarmbox_cli(args);
}

// a 2 × 2 study of short consensus runs, into `out`
std::vector<std::string> small_study(const fs::path& out, std::vector<std::string> extra = {},
                                     const std::string& seeds = "1:2") {
  std::vector<std::string> args{"sweep",   world_path("consensus_graph_path.yaml"), "--quiet", "--set",
                                "time.duration=0.3", "--vary", "controller.gain=0.5,1", "--seeds", seeds,
                                "--out",   out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files[fs::relative(e.path(), folder).string()] = read_text(e.path());
  return files;
}

// replaces the first occurrence of `from` in the file
void edit(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = read_text(file);
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  write_text(file, text);
}

}  // namespace

// Before: compare A B --out A replaced A with the comparison and exited 0; run --out STUDY replaced
// the whole study (the guard only looked for a summary.json).
TEST_CASE("no command writes over its own inputs, another kind's output, or a study") {
  ScratchFolder dir("lost-outputs");
  const fs::path a = dir.path() / "a", b = dir.path() / "b";
  REQUIRE(short_run(a).status == 0);
  REQUIRE(short_run(b, {"--set", "controller.gain=2"}).status == 0);
  const auto a_before = snapshot(a);

  // its own inputs, or a folder holding them
  Outcome o = swarmbox_cli({"compare", a.string(), b.string(), "--out", a.string()});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "one of this command's inputs"));
  o = swarmbox_cli({"compare", a.string(), b.string(), "--out", dir.path().string()});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "holds one of this command's inputs"));
  o = swarmbox_cli({"compare", a.string(), b.string(), "--out", (a / "cmp").string()});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "lies inside"));
  o = swarmbox_cli({"run", (a / "world.yaml").string(), "--out", a.string(), "-q"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "holds one of this command's inputs"));
  CHECK(snapshot(a) == a_before);

  // another kind's output
  const fs::path cmp = dir.path() / "cmp", study = dir.path() / "study";
  REQUIRE(swarmbox_cli({"compare", a.string(), b.string(), "--out", cmp.string()}).status == 0);
  o = short_run(cmp);
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "holds a comparison"));
  o = swarmbox_cli({"compare", a.string(), b.string(), "--out", b.string()});  // b is an input too
  CHECK(o.status == cli::kBadInput);
  REQUIRE(swarmbox_cli(small_study(study)).status == 0);
  const auto study_before = snapshot(study);
  o = short_run(study);
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "holds a study"));
  o = swarmbox_cli({"compare", a.string(), b.string(), "--out", study.string()});
  CHECK(o.status == cli::kBadInput);
  o = swarmbox_cli(small_study(a));  // a sweep over a run
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "holds a run"));
  // an unfinished study's journal is nobody's output folder
  fs::create_directories(dir.path() / "other.partial");
  write_text(dir.path() / "other.partial" / "study.json", "{}");
  o = swarmbox_cli(small_study(dir.path() / "other.partial"));
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "unfinished study's journal"));
  // a study's own runs are part of it
  const fs::path inner = study / "0_gain_0.5_seed_1";
  REQUIRE(fs::is_directory(inner));
  o = short_run(inner);
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "lies inside the study"));
  CHECK(snapshot(study) == study_before);
  CHECK(snapshot(a) == a_before);

  // the same kind replaces its own: a run a run, a sweep a sweep, a comparison a comparison
  CHECK(short_run(b).status == 0);
  CHECK(swarmbox_cli(small_study(study)).status == 0);
  CHECK(swarmbox_cli({"compare", a.string(), b.string(), "--out", cmp.string()}).status == 0);
}

// Before: a full disk during a sweep exited 0 ("12 of 12 runs failed"), finalized the study with every
// row saying "No space left on device", and left no DIR.partial to resume from.
TEST_CASE("a study that cannot write stops with exit 1 and keeps its journal for --resume") {
  ScratchFolder dir("lost-full-disk");
  const fs::path tiny = dir.path() / "tiny";
  SmallDisk disk(tiny, "300k");
  if (!disk.mounted()) {
    MESSAGE("cannot mount a small tmpfs here: the full-disk case is not exercised");
    return;
  }
  const fs::path out = tiny / "study";
  // every run writes its folder with figures: a few fit, then the disk is full
  const Outcome full = swarmbox_cli({"sweep", world_path("consensus_graph_path.yaml"), "--quiet", "--set",
                                     "time.duration=1", "--vary", "controller.gain=0.5,1,1.5,2", "--seeds", "1:3",
                                     "--out", out.string()});
  const bool partial_kept = fs::exists(tiny / "study.partial" / "study.json");
  const std::string journal = read_text(tiny / "study.partial" / "sweep.csv");
  const bool finalized = fs::exists(out);
  CHECK(disk.unmount());
  CHECK(full.status == cli::kFailure);
  CHECK(has(full.err, "No space left on device"));
  CHECK(has(full.err, "--resume"));
  CHECK(partial_kept);
  CHECK_FALSE(finalized);
  CHECK_FALSE(has(journal, "No space left"));  // no run is recorded as failed for the machine's reason
}

// Before: with study.json missing or cut short, --resume took the journal of another study as its own.
TEST_CASE("--resume refuses a journal it cannot tie to its study") {
  ScratchFolder dir("lost-resume");
  const fs::path out = dir.path() / "study", partial = dir.path() / "study.partial";
  // the journal of a study interrupted after its first row, then its description lost or cut
  REQUIRE(swarmbox_cli(small_study(out, {"--shard", "0/4"})).status == 0);
  fs::create_directories(partial);
  fs::copy(out / "sweep.csv", partial / "sweep.csv");
  fs::copy(out / "sweep_timing.csv", partial / "sweep_timing.csv");
  fs::remove_all(out);
  for (const std::string& description : {std::string(), std::string("{\"world\": \"consens")}) {
    fs::remove(partial / "study.json");
    if (!description.empty()) write_text(partial / "study.json", description);
    const Outcome o = swarmbox_cli(small_study(out, {"--resume"}));
    CHECK(o.status == cli::kBadInput);
    CHECK(has(o.err, "study.json"));
    CHECK_FALSE(fs::exists(out));
    CHECK(fs::exists(partial / "sweep.csv"));
  }
}

// Before: non-numeric cells in a shard's or journal's sweep.csv were dropped from the statistics
// (merge and resume exited 0); duplicate seeds or values faked n; a world file had no size limit.
TEST_CASE("what is read back is validated, named by file, row and column") {
  ScratchFolder dir("lost-read-back");
  const fs::path s0 = dir.path() / "s0", s1 = dir.path() / "s1";
  REQUIRE(swarmbox_cli(small_study(s0, {"--shard", "0/2", "--summary-only"})).status == 0);
  REQUIRE(swarmbox_cli(small_study(s1, {"--shard", "1/2", "--summary-only"})).status == 0);
  CHECK(swarmbox_cli({"merge", s0.string(), s1.string(), "--out", (dir / "whole")}).status == 0);
  // a number made a word: merge names the file, the line and the column
  const std::string csv = read_text(s1 / "sweep.csv");
  const auto row = csv.find('\n') + 1;
  std::vector<std::string> cells = split_csv_line(csv.substr(row, csv.find('\n', row) - row));
  const std::vector<std::string> header = split_csv_line(csv.substr(0, csv.find('\n')));
  const auto at = std::find(header.begin(), header.end(), "final_disagreement") - header.begin();
  REQUIRE(at < static_cast<long>(header.size()));
  edit(s1 / "sweep.csv", "," + cells[static_cast<std::size_t>(at)] + ",", ",oops,");
  Outcome o = swarmbox_cli({"merge", s0.string(), s1.string(), "--out", (dir / "merged")});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, (s1 / "sweep.csv").string() + ":2"));
  CHECK(has(o.err, "final_disagreement"));
  CHECK(has(o.err, "'oops'"));
  CHECK_FALSE(fs::exists(dir.path() / "merged"));
  // a flag that is neither true nor false
  write_text(s1 / "sweep.csv", csv);
  edit(s1 / "sweep.csv", ",false,", ",maybe,");
  o = swarmbox_cli({"merge", s0.string(), s1.string(), "--out", (dir / "merged")});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "'maybe'"));

  // duplicates would count one sample twice
  o = swarmbox_cli(small_study(dir.path() / "dup", {}, "1,1,2"));
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "seed 1 is given twice"));
  o = swarmbox_cli({"sweep", world_path("consensus_graph_path.yaml"), "--vary", "controller.gain=5,5.0", "--out",
                    dir / "dup"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "given twice"));
  CHECK_FALSE(fs::exists(dir.path() / "dup"));
  CHECK_FALSE(fs::exists(dir.path() / "dup.partial"));

  // a journal that is a device
  fs::remove(s1 / "sweep.csv");
  fs::create_symlink("/dev/zero", s1 / "sweep.csv");
  o = swarmbox_cli({"merge", s0.string(), s1.string(), "--out", (dir / "merged")});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "not a regular file"));

  // an endless file is read up to the limit, and said so
  o = swarmbox_cli({"check", "/dev/zero"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "/dev/zero"));
  CHECK(has(o.err, "MiB"));
}

// Before: compare accepted a summary.json of another shape and dropped that run's outcomes.
TEST_CASE("compare refuses a run folder whose files are not a run's") {
  ScratchFolder dir("lost-compare");
  const fs::path a = dir.path() / "a", b = dir.path() / "b";
  REQUIRE(short_run(a).status == 0);
  REQUIRE(short_run(b).status == 0);
  const std::string summary = read_text(b / "summary.json");
  for (const std::string& bad : {std::string("[1, 2, 3]"), std::string("{\"consensus\": 5}"),
                                 std::string("{\"consensus\": {\"predicted\": {\"points\": [[1, \"x\"]]}}}"), std::string("{\"collisions\": \"none\"}")}) {
    write_text(b / "summary.json", bad);
    const Outcome o = swarmbox_cli({"compare", a.string(), b.string(), "--out", dir / "cmp"});
    CHECK(o.status == cli::kBadInput);
    CHECK(has(o.err, (b / "summary.json").string()));
    CHECK_FALSE(fs::exists(dir.path() / "cmp"));
  }
  write_text(b / "summary.json", summary);
  // a metrics.csv without the column the comparison draws
  const std::string metrics = read_text(b / "metrics.csv");
  edit(b / "metrics.csv", "disagreement", "something_else");
  Outcome o = swarmbox_cli({"compare", a.string(), b.string(), "--out", dir / "cmp"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, (b / "metrics.csv").string()));
  write_text(b / "metrics.csv", metrics);
  // a device or an endless line where a run's file should be
  fs::rename(b / "trajectory.csv", dir.path() / "trajectory.csv");
  fs::create_symlink("/dev/zero", b / "trajectory.csv");
  o = swarmbox_cli({"compare", a.string(), b.string(), "--out", dir / "cmp"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "not a regular file"));
  fs::remove(b / "trajectory.csv");
  write_text(b / "trajectory.csv", std::string(100000, '1'));
  o = swarmbox_cli({"compare", a.string(), b.string(), "--out", dir / "cmp"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "longer than"));
  fs::remove(b / "trajectory.csv");
  fs::rename(dir.path() / "trajectory.csv", b / "trajectory.csv");
  CHECK(swarmbox_cli({"compare", a.string(), b.string(), "--out", dir / "cmp"}).status == 0);
}

// Before: check said ok, run failed in JSON writing with no file or key, sweep left an empty
// DIR.partial that blocked a rerun and --resume.
TEST_CASE("a world that is not UTF-8 is refused at load with its line and column, and nothing is left") {
  ScratchFolder dir("lost-utf8");
  const std::string good = read_text(world_path("consensus_graph_path.yaml"));
  std::string bad = good;
  const auto name = bad.find("name: Consensus");
  REQUIRE(name != std::string::npos);
  bad.insert(name + 6, "\xff\xfe");
  write_text(dir.path() / "bad.yaml", bad);
  const int line = static_cast<int>(std::count(bad.begin(), bad.begin() + static_cast<long>(name), '\n')) + 1;
  for (const std::string command : {"check", "run", "sweep"}) {
    std::vector<std::string> args{command, dir / "bad.yaml"};
    if (command != "check") args.insert(args.end(), {"--out", dir / "out", "-q"});
    if (command == "sweep") args.insert(args.end(), {"--vary", "controller.gain=1,2"});
    const Outcome o = swarmbox_cli(args);
    CHECK(o.status == cli::kBadInput);
    CHECK(has(o.err, dir / "bad.yaml" + ":" + std::to_string(line) + ":7"));
    CHECK(has(o.err, "UTF-8"));
  }
  CHECK(listing(dir.path()) == std::vector<std::string>{"bad.yaml"});
  // an overlong encoding and a lone surrogate are not UTF-8 either
  for (const std::string& wrong : {std::string("\xc0\xaf"), std::string("\xed\xa0\x80")}) {
    write_text(dir.path() / "bad.yaml", "name: x" + wrong + "\n" + good.substr(good.find("time:")));
    CHECK(swarmbox_cli({"check", dir / "bad.yaml"}).status == cli::kBadInput);
  }
  write_text(dir.path() / "bad.yaml", "name: Größe ✓\n" + good.substr(good.find("time:")));
  CHECK(swarmbox_cli({"check", dir / "bad.yaml"}).status == cli::kOk);
  // any argument: it ends up in the outputs
  const Outcome label = swarmbox_cli({"run", dir / "bad.yaml", "--out", dir / "out", "--set", "name=x\xff"});
  CHECK(label.status == cli::kBadInput);
  CHECK(has(label.err, "not UTF-8"));
  CHECK(listing(dir.path()) == std::vector<std::string>{"bad.yaml"});
}

// Before: a registration that threw in a plugin's static initializer, or compute() throwing what is
// not a std::exception, aborted the process (134) — a whole study lost; a second registration of
// a name silently replaced the first; resized controls went unchecked (out-of-bounds reads).
TEST_CASE("a plugin cannot take the process down by mistake") {
  ScratchFolder dir("lost-plugins");
  const std::string world = world_path("consensus_graph_path.yaml");
  Ran r = run_program({"check", world, "--plugin", plugin("bad_registration")}, dir.path());
  CHECK(r.status == cli::kBadInput);
  CHECK(has(r.err, "--plugin " + plugin("bad_registration")));
  CHECK(has(r.err, "'flocking' is built in"));
  CHECK(has(r.err, "'my law' must be an identifier"));

  r = run_program({"check", world, "--plugin", plugin("same_name_a"), "--plugin", plugin("same_name_b")}, dir.path());
  CHECK(r.status == cli::kBadInput);
  CHECK(has(r.err, "registered twice"));
  CHECK(has(r.err, plugin("same_name_a")));
  CHECK(has(r.err, plugin("same_name_b")));

  const std::string laws = plugin("misbehaving_laws");
  r = run_program({"run", world, "--plugin", laws, "--set", "controller={type: throws_int}", "--out", dir / "out", "-q"},
                  dir.path());
  CHECK(r.status == cli::kFailure);
  CHECK(has(r.err, "'throws_int' controller threw an exception that is not a std::exception at step 3"));
  CHECK_FALSE(fs::exists(dir.path() / "out"));

  r = run_program({"run", world, "--plugin", laws, "--set", "controller={type: resizes_controls}", "--out",
                   dir / "out", "-q"},
                  dir.path());
  CHECK(r.status == cli::kFailure);
  CHECK(has(r.err, "'resizes_controls' controller resized its controls to 1 and 0 inputs at step 0"));

  // in a study, the law's failure is that run's row; the study goes on and is written
  r = run_program({"sweep", world, "--plugin", laws, "--set", "controller={type: throws_int}", "--vary",
                   "controller.at_step=5,100000", "--set", "time.duration=0.5", "--out", dir / "study", "-q"},
                  dir.path());
  CHECK(r.status == cli::kOk);
  const std::string csv = read_text(dir.path() / "study" / "sweep.csv");
  CHECK(has(csv, "not a std::exception at step 5"));
  CHECK(count_lines(csv) == 3);

  // a crash says whose law it was, then dies of it
  r = run_program({"run", world, "--plugin", laws, "--set", "controller={type: crashes}", "--out", dir / "out", "-q"},
                  dir.path());
  CHECK(r.signal == SIGSEGV);
  CHECK(has(r.err, "segmentation fault while controller 'crashes' of plugin " + laws));
  CHECK_FALSE(fs::exists(dir.path() / "out"));
}

// A law that never returns never sees the stop flag: the second Ctrl-C ends the process.
TEST_CASE("a second Ctrl-C ends a run whose law is stuck") {
  ScratchFolder dir("lost-stuck");
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    const std::string world = world_path("consensus_graph_path.yaml"), out = dir / "out",
                      laws = plugin("misbehaving_laws");
    execl(SWARMBOX_BINARY, "swarmbox", "run", world.c_str(), "--plugin", laws.c_str(), "--set",
          "controller={type: spins}", "--out", out.c_str(), "-q", static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path temporary = dir.path() / (".out.tmp-" + std::to_string(child));
  for (int i = 0; i < 2000 && !fs::exists(temporary); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  kill(child, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  int status = 0;
  CHECK(waitpid(child, &status, WNOHANG) == 0);  // the law still spins: the flag is not seen
  kill(child, SIGINT);
  REQUIRE(waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGINT);
  CHECK_FALSE(fs::exists(dir.path() / "out"));
}

// Before: `nohup swarmbox sweep ... &` died on SIGHUP: swarmbox installed its handler over the
// inherited "ignore".
TEST_CASE("a signal the parent ignores stays ignored, the others still stop the run cleanly") {
  ScratchFolder dir("lost-nohup");
  write_text(dir.path() / "long.yaml", R"(name: long
time: {dt: 0.001, duration: 1000000}
physics: euler
robots:
  - {model: single_integrator, position: [2, 1]}
controller: {type: potential_field, goal: [6, 6], beta: 0}
)");
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    signal(SIGHUP, SIG_IGN);  // what nohup does
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    const std::string world = dir / "long.yaml", out = dir / "out";
    execl(SWARMBOX_BINARY, "swarmbox", "run", world.c_str(), "--out", out.c_str(), "-q", static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path temporary = dir.path() / (".out.tmp-" + std::to_string(child));
  for (int i = 0; i < 2000 && !fs::exists(temporary); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  REQUIRE(fs::exists(temporary));
  kill(child, SIGHUP);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  int status = 0;
  CHECK(waitpid(child, &status, WNOHANG) == 0);  // still running
  kill(child, SIGTERM);
  REQUIRE(waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 128 + SIGTERM);
  CHECK_FALSE(fs::exists(temporary));
}
