// Nothing lost, third round (issue 50): scratch space, what makes a folder swarmbox's, and every
// file a command writes beside the user's (--junit, report --out). Each case names what it did on
// the main before the fix.
#include <doctest/doctest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "support.hpp"
#include "swarmbox/outputs/junit_xml.hpp"
#include "swarmbox/outputs/output_folder.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> short_run(const fs::path& out, const std::vector<std::string>& more = {}) {
  std::vector<std::string> args{"run", world_path("consensus_graph_path.yaml"), "--set", "time.duration=1", "--no-plots",
                                "-q", "--out", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}


}  // namespace

// Before: with $TMPDIR full, run printed "wrote o/trajectory.csv", exited 0 and the file was empty;
// with --format hdf5 the error was right, then the process died of SIGSEGV at exit.
TEST_CASE("a full scratch space fails the run, names TMPDIR, and writes nothing") {
  ScratchFolder dir("rule-tmpdir");
  const fs::path tiny = dir.path() / "tiny";
  SmallDisk disk(tiny, "200k");
  if (!disk.mounted()) {
    MESSAGE("cannot mount a small tmpfs here: the full-scratch case is not exercised");
    return;
  }
  const ScopedEnv tmpdir("TMPDIR", tiny.string());
  for (const std::string format : {"csv", "hdf5", "csv,hdf5"}) {
    CAPTURE(format);
    const fs::path out = dir.path() / ("o_" + format);
    // 2,000 steps of 50 robots: several MB of trajectory, far more than the scratch space holds
    const Ran r = run_program({"run", world_path("consensus_all_to_all_50.yaml"), "--set", "time.duration=20",
                               "--no-plots", "--format", format, "--out", out.string()},
                              dir.path());
    CHECK(r.signal == 0);  // no crash on the way out
    CHECK(r.status == 1);
    CHECK(has(r.err, "No space left on device"));
    CHECK(has(r.err, "TMPDIR"));
    CHECK_FALSE(has(r.out, "wrote"));
    CHECK_FALSE(fs::exists(out));
  }
  // a sweep's runs spool too: the study stops, no run is recorded as done with an empty trajectory
  const Ran sweep = run_program({"sweep", world_path("consensus_all_to_all_50.yaml"), "--quiet", "--set",
                                 "time.duration=20", "--vary", "controller.gain=0.5,1", "--out",
                                 (dir.path() / "study").string()},
                                dir.path());
  CHECK(sweep.signal == 0);
  CHECK(sweep.status != 0);
  CHECK_FALSE(fs::exists(dir.path() / "study"));
}

// Before: any folder holding a file named summary.json counted as a run and was replaced whole,
// the user's other files with it.
TEST_CASE("only a folder swarmbox marked is replaced, and never with files it did not write") {
  ScratchFolder dir("rule-marker");
  const fs::path lookalike = dir.path() / "lookalike";
  fs::create_directories(lookalike);
  write_text(lookalike / "summary.json", "");
  write_text(lookalike / "model.weights", "precious");
  Outcome o = swarmbox_cli(short_run(lookalike));
  CHECK(o.status == 2);
  CHECK(has(o.err, "did not mark as its output"));
  CHECK(read_text(lookalike / "model.weights") == "precious");

  // a real run, then a file of the user's added to it: the next run into it is refused
  const fs::path run = dir.path() / "run";
  REQUIRE(swarmbox_cli(short_run(run)).status == 0);
  const auto marker = read_folder_marker(run);
  REQUIRE(marker);
  CHECK(marker->complete);
  CHECK(std::find(marker->files.begin(), marker->files.end(), "summary.json") != marker->files.end());
  fs::create_directories(run / "notes");
  write_text(run / "notes" / "model.weights", "precious");
  o = swarmbox_cli(short_run(run));
  CHECK(o.status == 2);
  CHECK(has(o.err, "files swarmbox did not write there (notes, notes/model.weights)"));
  CHECK(read_text(run / "notes" / "model.weights") == "precious");
  // taken out again, the run is the marked run it was: replaced as before
  fs::remove_all(run / "notes");
  CHECK(swarmbox_cli(short_run(run)).status == 0);
  CHECK(fs::exists(run / "summary.json"));
}

// Before: leftover temporaries were matched by name prefix: a run into o deleted a user's
// .o.tmp-notes/ and the live temporary folder of a concurrent run into o.tmp-1.
TEST_CASE("a run removes only the temporary folders a killed run of its own target left") {
  ScratchFolder dir("rule-stale");
  const fs::path out = dir.path() / "o";
  fs::create_directories(dir.path() / ".o.tmp-notes");
  write_text(dir.path() / ".o.tmp-notes" / "mine.txt", "precious");
  // what a run into o.tmp-1 writes into while it runs, marked as unfinished
  const fs::path live = dir.path() / ".o.tmp-1.tmp-4242";
  fs::create_directories(live);
  write_text(live / kFolderMarker, "{\"swarmbox_folder\": 1, \"kind\": \"run\", \"complete\": false}\n");
  // a killed run of o's own: removed
  const fs::path dead = dir.path() / ".o.tmp-4243";
  fs::create_directories(dead);
  write_text(dead / kFolderMarker, "{\"swarmbox_folder\": 1, \"kind\": \"run\", \"complete\": false}\n");
  write_text(dead / "trajectory.csv", "step,t\n");
  const Outcome o = swarmbox_cli(short_run(out));
  CHECK(o.status == 0);
  CHECK(read_text(dir.path() / ".o.tmp-notes" / "mine.txt") == "precious");
  CHECK(fs::exists(live / kFolderMarker));
  CHECK_FALSE(fs::exists(dead));
}

// Before: the lock file beside --out followed links: a planted .o.lock -> victim was overwritten
// with the run's pid; a hard link was truncated.
TEST_CASE("the lock beside the output folder writes through no link") {
  ScratchFolder dir("rule-lock");
  const fs::path victim = dir.path() / "victim.txt";
  write_text(victim, "precious");
  fs::create_symlink(victim, dir.path() / ".o.lock");
  Outcome o = swarmbox_cli(short_run(dir.path() / "o"));
  CHECK(o.status == 2);
  CHECK(has(o.err, "is a symbolic link"));
  CHECK(read_text(victim) == "precious");
  fs::remove(dir.path() / ".o.lock");
  fs::create_hard_link(victim, dir.path() / ".o.lock");
  o = swarmbox_cli(short_run(dir.path() / "o"));
  CHECK(o.status == 0);
  CHECK(read_text(victim) == "precious");
}

// Before: a law that called os.chdir() mid-run moved a relative --out.
TEST_CASE("an output folder named relative to the working directory stays there when the directory changes") {
  ScratchFolder dir("rule-chdir");
  const fs::path home = fs::current_path();
  fs::create_directories(dir.path() / "elsewhere");
  fs::current_path(dir.path());
  {
    OutputTransaction into("relative", {});
    write_text(into.folder() / "summary.json", "{}\n");
    fs::current_path(dir.path() / "elsewhere");  // what os.chdir() in a law does
    into.commit();
  }
  fs::current_path(home);
  CHECK(fs::exists(dir.path() / "relative" / "summary.json"));
  CHECK_FALSE(fs::exists(dir.path() / "elsewhere" / "relative"));
}

// Before: test --junit FILE overwrote whatever FILE was (the world under test, a run's
// summary.json); --out tr --junit tr/custom.xml wrote into the old tr, which the swap then threw
// away; a missing folder failed after every scenario ran.
TEST_CASE("--junit writes only a file of its own, outside every folder swarmbox replaces") {
  ScratchFolder dir("rule-junit");
  const fs::path world = dir.path() / "w.yaml";
  fs::copy_file(world_path("consensus_graph_path.yaml"), world);  // it has expect:
  const std::string world_text = read_text(world);
  auto test = [&](const std::string& junit, const std::vector<std::string>& more = {}) {
    std::vector<std::string> args{"test", world.string(), "-q", "--junit", junit};
    args.insert(args.end(), more.begin(), more.end());
    return swarmbox_cli(args);
  };
  Outcome o = test(world.string());
  CHECK(o.status == 2);
  CHECK(has(o.err, "is one of this command's inputs"));
  CHECK(read_text(world) == world_text);

  const fs::path run = dir.path() / "run";
  REQUIRE(swarmbox_cli(short_run(run)).status == 0);
  const std::string summary = read_text(run / "summary.json");
  o = test((run / "summary.json").string());
  CHECK(o.status == 2);
  CHECK(has(o.err, "a run's folder"));
  CHECK(read_text(run / "summary.json") == summary);

  o = test((dir.path() / "tr" / "custom.xml").string(), {"--out", (dir.path() / "tr").string()});
  CHECK(o.status == 2);
  CHECK(has(o.err, "this command's --out"));
  CHECK_FALSE(fs::exists(dir.path() / "tr"));

  o = test((dir.path() / "missing" / "junit.xml").string());
  CHECK(o.status == 2);
  CHECK(has(o.err, "does not exist"));
  CHECK_FALSE(has(o.out, "passed"));  // refused before any scenario ran

  const fs::path notes = dir.path() / "notes.xml";
  write_text(notes, "<notes/>");
  o = test(notes.string());
  CHECK(o.status == 2);
  CHECK(has(o.err, "is not a JUnit report swarmbox wrote"));
  CHECK(read_text(notes) == "<notes/>");

  // its own report it replaces
  const fs::path junit = dir.path() / "junit.xml";
  REQUIRE(test(junit.string()).status == 0);
  CHECK(is_junit_report(junit));
  CHECK(test(junit.string()).status == 0);
}

// Before: report RUN --out RUN/report.html replaced the run's own page; --out RUN/ put the PDF
// where the next run into RUN deletes it.
TEST_CASE("report --out writes neither into a run's folder nor over a file it did not write") {
  ScratchFolder dir("rule-report");
  const fs::path run = dir.path() / "run";
  REQUIRE(swarmbox_cli(short_run(run)).status == 0);
  const std::string page = read_text(run / "report.html");
  Outcome o = swarmbox_cli({"report", run.string(), "--out", (run / "report.html").string(), "-q"});
  CHECK(o.status == 2);
  CHECK(has(o.err, "a run's folder"));
  CHECK(read_text(run / "report.html") == page);
  o = swarmbox_cli({"report", run.string(), "--out", run.string() + "/", "-q"});
  CHECK(o.status == 2);
  CHECK(has(o.err, "a run's folder"));

  const fs::path thesis = dir.path() / "thesis.html";
  write_text(thesis, "<p>my thesis</p>");
  o = swarmbox_cli({"report", run.string(), "--out", thesis.string(), "-q"});
  CHECK(o.status == 2);
  CHECK(has(o.err, "is not a report swarmbox wrote"));
  CHECK(read_text(thesis) == "<p>my thesis</p>");

  const fs::path mine = dir.path() / "lab.html";
  CHECK(swarmbox_cli({"report", run.string(), "--out", mine.string(), "-q"}).status == 0);
  CHECK(swarmbox_cli({"report", run.string(), "--out", mine.string(), "-q"}).status == 0);  // its own: replaced
}

namespace {

// a stand-in for Chromium: a shell script given as SWARMBOX_CHROMIUM
fs::path fake_chromium(const fs::path& dir, const std::string& body) {
  const fs::path script = dir / "chromium";
  write_text(script, "#!/bin/sh\nfor a in \"$@\"; do case $a in --print-to-pdf=*) out=${a#--print-to-pdf=};; esac; done\n" +
                         body);
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

// a process is gone when it cannot be signalled or is a zombie waiting for its reaper
bool gone(pid_t pid) {
  if (::kill(pid, 0) != 0) return true;
  const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
  const auto close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] == 'Z';
}

}  // namespace

// Before: a fake Chromium writing garbage gave exit 0 and a non-PDF; SIGTERM while Chromium printed
// left its processes and the scratch folders behind.
TEST_CASE("report's PDF is a whole PDF, and a signal ends its Chromium and removes its scratch") {
  ScratchFolder dir("rule-report-chromium");
  const fs::path run = dir.path() / "run", scratch = dir.path() / "tmp";
  fs::create_directories(scratch);
  REQUIRE(swarmbox_cli(short_run(run)).status == 0);
  const ScopedEnv tmpdir("TMPDIR", scratch.string());
  {
    const ScopedEnv chromium("SWARMBOX_CHROMIUM", fake_chromium(dir.path(), "echo garbage > \"$out\"\n").string());
    const Outcome o = swarmbox_cli({"report", run.string(), "--out", (dir.path() / "lab.pdf").string(), "-q"});
    CHECK(o.status == 1);
    CHECK(has(o.err, "not a whole PDF"));
    CHECK_FALSE(fs::exists(dir.path() / "lab.pdf"));
    CHECK(listing(scratch).empty());
  }
  const fs::path pids = dir.path() / "pids";
  const ScopedEnv chromium(
      "SWARMBOX_CHROMIUM",
      fake_chromium(dir.path(), "sleep 60 & echo $! >> " + pids.string() + "\necho $$ >> " + pids.string() + "\nwait\n")
          .string());
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const int quiet = ::open("/dev/null", O_WRONLY);
    dup2(quiet, 1);
    dup2(quiet, 2);
    execl(SWARMBOX_BINARY, "swarmbox", "report", run.c_str(), "--out", (dir.path() / "lab.pdf").c_str(), "-q",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 2000 && count_lines(read_text(pids)) < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  REQUIRE(count_lines(read_text(pids)) == 2);  // Chromium (the script) and a helper of its own
  ::kill(child, SIGTERM);
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 128 + SIGTERM);
  std::istringstream lines(read_text(pids));
  for (pid_t pid; lines >> pid;) {
    bool ended = false;
    for (int i = 0; i < 200 && !(ended = gone(pid)); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    CHECK(ended);
  }
  CHECK(listing(scratch).empty());
  CHECK_FALSE(fs::exists(dir.path() / "lab.pdf"));
}

// Before: --out '', --seeds '', --max-memory 99999999999999999999999G, SOURCE_DATE_EPOCH=yesterday
// (dated 1970), notes: /etc/passwd (embedded), a non-UTF-8 notes file, and `test` of a folder with
// no worlds (exit 0) were all accepted.
TEST_CASE("arguments that say nothing, or too much, are refused before anything runs") {
  ScratchFolder dir("rule-refusals");
  const std::string world = world_path("consensus_graph_path.yaml");
  Outcome o = swarmbox_cli({"run", world, "--out", "", "-q"});
  CHECK(o.status == 2);
  CHECK(has(o.err, "must not be empty"));
  o = swarmbox_cli({"sweep", world, "--vary", "controller.gain=1,2", "--seeds", "", "--out", dir / "s", "-q"});
  CHECK(o.status == 2);
  CHECK_FALSE(fs::exists(dir.path() / "s"));
  o = swarmbox_cli({"check", world, "--max-memory", "99999999999999999999999G"});
  CHECK(o.status == 2);
  CHECK(has(o.err, "more than any machine has"));
  // before: the run went to its end, then the H.264 encoder refused a time base of 0
  o = swarmbox_cli({"run", world, "--video", "--fps", "1e-300", "--out", dir / "v", "-q"});
  CHECK(o.status == 2);
  CHECK(has(o.err, "fps 1e-300: frames per second must be from 0.001 to 240"));
  CHECK_FALSE(fs::exists(dir.path() / "v"));

  // swarmbox test of nothing: pytest's "no tests ran", exit 5
  fs::create_directories(dir.path() / "empty");
  o = swarmbox_cli({"test", (dir.path() / "empty").string()});
  CHECK(o.status == cli::kNoTests);
  CHECK(has(o.out, "no world to test"));
  o = swarmbox_cli({"test", world, "-k", "no such world"});
  CHECK(o.status == cli::kNoTests);

  // the report's date and notes
  const fs::path run = dir.path() / "run";
  REQUIRE(swarmbox_cli(short_run(run)).status == 0);
  {
    const ScopedEnv epoch("SOURCE_DATE_EPOCH", "yesterday");
    o = swarmbox_cli({"report", run.string(), "--out", (dir.path() / "r.html").string(), "-q"});
    CHECK(o.status == 2);
    CHECK(has(o.err, "SOURCE_DATE_EPOCH=yesterday"));
  }
  write_text(dir.path() / "passwd.yaml", "title: T\nnotes: /etc/passwd\n");
  o = swarmbox_cli({"report", run.string(), "--config", (dir.path() / "passwd.yaml").string(), "--out",
                    (dir.path() / "r.html").string(), "-q"});
  CHECK(o.status == 2);
  CHECK(has(o.err, "no absolute path"));
  write_text(dir.path() / "latin1.yaml", "title: T\nnotes: latin1.md\n");
  write_text(dir.path() / "latin1.md", "caf\xe9\n");
  o = swarmbox_cli({"report", run.string(), "--config", (dir.path() / "latin1.yaml").string(), "--out",
                    (dir.path() / "r.html").string(), "-q"});
  CHECK(o.status == 2);
  CHECK(has(o.err, "not UTF-8"));
  CHECK_FALSE(fs::exists(dir.path() / "r.html"));
}

// Before: a failing scenario whose outputs did not fit turned from FAIL into ERROR, and the
// folder was committed without them.
TEST_CASE("a full disk under test --out keeps the FAIL a FAIL and the folder as it was") {
  ScratchFolder dir("rule-test-out");
  const fs::path tiny = dir.path() / "tiny";
  SmallDisk disk(tiny, "300k");
  if (!disk.mounted()) {
    MESSAGE("cannot mount a small tmpfs here: the full-disk case of test --out is not exercised");
    return;
  }
  // 50 robots for 20 s: a trajectory of several MB, which the disk cannot hold
  const std::string world = read_text(world_path("consensus_all_to_all_50.yaml"));
  fs::create_directories(dir.path() / "worlds");
  write_text(dir.path() / "worlds" / "fails.yaml",
             world.substr(0, world.find("expect:")) + "\nexpect: [{min_clearance: {at_least: 100}}]\n");
  const Ran r = run_program({"test", (dir.path() / "worlds").string(), "--set", "time.duration=20", "--out",
                             (tiny / "report").string(), "--junit", (dir.path() / "junit.xml").string()},
                            dir.path());
  CHECK(r.signal == 0);
  CHECK(r.status == 1);
  CHECK(has(r.out, "FAIL  "));
  CHECK_FALSE(has(r.out, "ERROR"));
  CHECK(has(r.err, "No space left on device"));
  CHECK(has(r.err, "is as it was"));
  CHECK_FALSE(fs::exists(tiny / "report"));
  CHECK(has(read_text(dir.path() / "junit.xml"), "<failure"));
  // ... and leaves no temporary folder behind (one whose marker did not fit could not be told apart)
  CHECK(listing(tiny).empty());
}

// Found by the abuse run after the first increment: each deleted or claimed a user's file, or
// reported success for nothing.
TEST_CASE("no link, forged marker, journal or shard makes a command delete or claim a user's file") {
  ScratchFolder dir("rule-claims");
  const fs::path photos = dir.path() / "photos";
  fs::create_directories(photos);
  write_text(photos / "frame_000000.png", "mine");
  // a folder of the run's replaced by a link: the link goes, not what it points at
  REQUIRE(swarmbox_cli(short_run(dir.path() / "r", {"--frames"})).status == 0);
  fs::remove_all(dir.path() / "r" / "frames");
  fs::create_directory_symlink(photos, dir.path() / "r" / "frames");
  CHECK(swarmbox_cli(short_run(dir.path() / "r", {"--frames"})).status == 0);
  CHECK(read_text(photos / "frame_000000.png") == "mine");
  // a marker naming files outside its folder is no marker of swarmbox's
  write_text(dir.path() / "victim.txt", "mine");
  REQUIRE(swarmbox_cli(short_run(dir.path() / "r2")).status == 0);
  std::string marker = read_text(dir.path() / "r2" / ".swarmbox-folder");
  marker.insert(marker.find("\"files\": [") + 10, "\"../victim.txt\", \"" + (dir.path() / "victim.txt").string() + "\",");
  write_text(dir.path() / "r2" / ".swarmbox-folder", marker);
  CHECK(swarmbox_cli(short_run(dir.path() / "r2")).status == cli::kBadInput);
  CHECK(read_text(dir.path() / "victim.txt") == "mine");

  // a shard's run folder holding a user's file, or a link, is not merged
  const auto shard = [&](const char* index, const fs::path& out) {
    return swarmbox_cli({"sweep", world_path("consensus_graph_path.yaml"), "-q", "--set", "time.duration=1", "--vary",
                         "controller.gain=1,2", "--shard", index, "--out", out.string()});
  };
  REQUIRE(shard("0/2", dir.path() / "sh0").status == 0);
  REQUIRE(shard("1/2", dir.path() / "sh1").status == 0);
  write_text(dir.path() / "sh0" / "0_1" / "mine.txt", "mine");
  Outcome o = swarmbox_cli({"merge", dir / "sh0", dir / "sh1", "--out", dir / "m", "-q"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "holds files its run did not write (mine.txt)"));
  fs::remove_all(dir.path() / "sh0" / "0_1");
  fs::create_directory_symlink(dir.path() / "sh1" / "1_2", dir.path() / "sh0" / "0_1");
  o = swarmbox_cli({"merge", dir / "sh0", dir / "sh1", "--out", dir / "m", "-q"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "is a symbolic link"));
  CHECK_FALSE(fs::exists(dir.path() / "m"));
  // ... nor a file in it replaced by a link (copied, it would bring the file it points at along)
  fs::remove(dir.path() / "sh0" / "0_1");
  REQUIRE(shard("0/2", dir.path() / "sh0").status == 0);
  fs::remove(dir.path() / "sh0" / "0_1" / "summary.json");
  fs::create_symlink(dir.path() / "victim.txt", dir.path() / "sh0" / "0_1" / "summary.json");
  o = swarmbox_cli({"merge", dir / "sh0", dir / "sh1", "--out", dir / "m", "-q"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "summary.json is a symbolic link"));
  CHECK_FALSE(fs::exists(dir.path() / "m"));

  // a run inside another run's folder: the next run into that one would replace it whole
  o = swarmbox_cli(short_run(dir.path() / "r2b"));
  REQUIRE(o.status == 0);
  o = swarmbox_cli(short_run(dir.path() / "r2b" / "sub"));
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "lies inside a run's folder"));
  CHECK_FALSE(fs::exists(dir.path() / "r2b" / "sub"));

  // a journal holding a user's file is not resumed (the study would list it, the next run delete it)
  REQUIRE(shard("0/2", dir.path() / "j0").status == 0);
  fs::rename(dir.path() / "j0", dir.path() / "j.partial");
  for (const char* end_output : {"summary.json", "world.yaml"}) fs::remove(dir.path() / "j.partial" / end_output);
  write_text(dir.path() / "j.partial" / "notes.txt", "mine");
  o = swarmbox_cli({"sweep", world_path("consensus_graph_path.yaml"), "-q", "--set", "time.duration=1", "--vary",
                    "controller.gain=1,2", "--shard", "0/2", "--resume", "--out", dir / "j"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "holds files swarmbox did not write (notes.txt)"));
  CHECK(read_text(dir.path() / "j.partial" / "notes.txt") == "mine");
}

TEST_CASE("a study none of whose runs ran, and a test of worlds none of which expects anything, are no success") {
  ScratchFolder dir("rule-nothing-measured");
  // before: exit 0, "2 of 2 runs failed"
  Outcome o = swarmbox_cli({"sweep", world_path("consensus_graph_path.yaml"), "-q", "--set", "time.duration=1",
                            "--vary", "controller.gain=1e308,1e307", "--out", dir / "s"});
  CHECK(o.status == cli::kFailure);
  CHECK(has(o.err, "every run of the study failed"));
  // before: "0 passed, 0 failed, 1 skipped", exit 0: a CI job green with no test
  o = swarmbox_cli({"test", world_path("consensus_graph_two_pairs.yaml")});
  CHECK(o.status == cli::kNoTests);
  CHECK(has(o.out, "without an expect: block"));
  // before: the --set was recorded in study.json and every run took the sweep's value
  o = swarmbox_cli({"sweep", world_path("consensus_graph_path.yaml"), "-q", "--vary", "controller.gain=1,2", "--set",
                    "controller.gain=5", "--out", dir / "t"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "name the same value"));
  CHECK_FALSE(fs::exists(dir.path() / "t"));
}
