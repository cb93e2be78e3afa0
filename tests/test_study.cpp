// Studies: grids of keys × seeds, their statistics, shards joined by merge, and resumed studies —
// all giving the same files. (mpirun itself is tested by study_mpi.sh, against the real binary.)
#include <doctest/doctest.h>

#include <cmath>
#include <tuple>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "support.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/study/statistics.hpp"
#include "swarmbox/study/study_outputs.hpp"
#include "swarmbox/study/sweep.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

// the study of the tests: 2 robot counts × 3 gains × 4 seeds = 24 short consensus runs
std::vector<std::string> grid_study(const fs::path& out, std::vector<std::string> extra = {},
                                    const std::string& seeds = "1:4") {
  std::vector<std::string> args{"sweep",
                                world_path("consensus_convergence_vs_n.yaml"),
                                "--quiet",
                                "--set",
                                "time.duration=1.5",
                                "--vary",
                                "robots[0].count=5,10",
                                "--vary",
                                "controller.gain=0.5,1,2",
                                "--seeds",
                                seeds,
                                "--out",
                                out};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

const char* const kReproducible[] = {"sweep.csv",   "sweep_stats.csv", "summary.json", "study.json",
                                     "report.html", "world.yaml",      "sweep.png",    "sweep_heatmap.png"};

// a CSV's column by name
std::vector<std::string> column(const std::string& csv, const std::string& name) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < csv.size()) {
    const std::size_t end = csv.find('\n', start);
    lines.push_back(csv.substr(start, end - start));
    start = end + 1;
  }
  const std::vector<std::string> header = split_csv_line(lines[0]);
  const auto at = std::find(header.begin(), header.end(), name) - header.begin();
  REQUIRE(at < static_cast<long>(header.size()));
  std::vector<std::string> cells;
  for (std::size_t i = 1; i < lines.size(); ++i)
    cells.push_back(split_csv_line(lines[i])[static_cast<std::size_t>(at)]);
  return cells;
}

}  // namespace

TEST_CASE("Student's t quantiles match the tables") {
  CHECK(student_t_quantile(0.975, 1) == doctest::Approx(12.706204736).epsilon(1e-9));
  CHECK(student_t_quantile(0.975, 2) == doctest::Approx(4.302652730).epsilon(1e-9));
  CHECK(student_t_quantile(0.975, 3) == doctest::Approx(3.182446305).epsilon(1e-9));
  CHECK(student_t_quantile(0.975, 10) == doctest::Approx(2.228138852).epsilon(1e-9));
  CHECK(student_t_quantile(0.975, 29) == doctest::Approx(2.045229642).epsilon(1e-9));
  CHECK(student_t_quantile(0.975, 1e6) == doctest::Approx(1.959966).epsilon(1e-6));
  CHECK(student_t_quantile(0.025, 3) == doctest::Approx(-3.182446305).epsilon(1e-9));
  CHECK_THROWS_AS(student_t_quantile(1.0, 3), std::invalid_argument);
}

TEST_CASE("a spread is the mean, the sample deviation and the t interval, a proportion's interval is Wilson's") {
  const Spread s = spread_of({1.0, 2.0, 4.0, 9.0});
  CHECK(s.n == 4);
  CHECK(s.mean == 4.0);
  // by hand: squares about the mean 9 + 4 + 0 + 25 = 38, over n − 1 = 3
  CHECK(s.std == doctest::Approx(std::sqrt(38.0 / 3.0)));
  CHECK(s.min == 1.0);
  CHECK(s.max == 9.0);
  const double half = 3.182446305 * std::sqrt(38.0 / 3.0) / 2.0;  // t(0.975, 3) · s / √4
  CHECK(s.low == doctest::Approx(4.0 - half));
  CHECK(s.high == doctest::Approx(4.0 + half));
  const Spread one = spread_of({2.5});
  CHECK(one.mean == 2.5);
  CHECK(std::isnan(one.std));
  CHECK(std::isnan(one.low));
  CHECK(spread_of({}).n == 0);
  // 1 of 4: p = 0.25, z = 1.96: centre (0.25 + z²/8) / (1 + z²/4), half z/(1 + z²/4)·√(p(1−p)/4 + z²/64)
  const double z = 1.959963984540054, z2 = z * z;
  const double centre = (0.25 + z2 / 8) / (1 + z2 / 4), w = z / (1 + z2 / 4) * std::sqrt(0.25 * 0.75 / 4 + z2 / 64);
  const Spread p = proportion_spread({1.0, 0.0, 0.0, 0.0});
  CHECK(p.mean == 0.25);
  CHECK(p.low == doctest::Approx(centre - w));
  CHECK(p.high == doctest::Approx(centre + w));
  CHECK(proportion_spread({0.0, 0.0}).low == 0.0);
  CHECK(proportion_spread({0.0, 0.0}).high > 0.5);  // two runs say little
}

TEST_CASE("seeds are FIRST:LAST or a list") {
  CHECK(parse_seeds("1:4") == std::vector<std::uint64_t>{1, 2, 3, 4});
  CHECK(parse_seeds("7") == std::vector<std::uint64_t>{7});
  CHECK(parse_seeds("3,9,27") == std::vector<std::uint64_t>{3, 9, 27});
  for (const char* bad : {"4:1", "a", "", "1:", "1,,2", "-3"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(parse_seeds(bad), std::invalid_argument);
  }
}

TEST_CASE("a world's sweep block lists several keys and the seeds, bad seeds name their line") {
  const std::string base = R"(name: s
time: {dt: 0.01, duration: 1}
robots: [{model: single_integrator, radius: 0, count: 3, position: {uniform: {min: [0, 0], max: [1, 1]}}}]
network: {type: complete}
controller: {type: consensus}
)";
  const World w = world_from_yaml(base + R"(sweep:
  vary:
    - {key: "robots[0].count", values: [3, 6]}
    - {key: controller.gain, values: [1, 2, 4], labels: [slow, mid, fast]}
  seeds: 1:5
)");
  REQUIRE(w.sweep);
  REQUIRE(w.sweep->axes.size() == 2);
  CHECK(w.sweep->axes[1].labels == std::vector<std::string>{"slow", "mid", "fast"});
  CHECK(w.sweep->seeds.size() == 5);
  CHECK(world_from_yaml(base + "sweep: {key: seed, values: [1, 2], seeds: [4, 8]}\n").sweep->seeds ==
        std::vector<std::uint64_t>{4, 8});
  CHECK_THROWS_WITH_AS(world_from_yaml(base + "sweep: {key: seed, values: [1], seeds: \"9:2\"}\n", "s.yaml"),
                       doctest::Contains("s.yaml:6:"), WorldError);
  CHECK_THROWS_WITH_AS(world_from_yaml(base + "sweep: {key: seed, values: [1], seeds: \"9:2\"}\n", "s.yaml"),
                       doctest::Contains("sweep.seeds"), WorldError);
}

TEST_CASE("a study numbers its runs: the first key slowest, the seed fastest") {
  const Study study(world_path("consensus_convergence_vs_n.yaml"), {},
                    {{{"robots[0].count", {"5", "10"}, {}}, {"controller.gain", {"0.5", "1", "2"}, {}}}, {1, 2, 3, 4}});
  CHECK(study.size() == 24);
  CHECK(study.grid_points() == 6);
  const StudyRun r = study.run(13);  // grid point 3 (count 10, gain 0.5), seed 2
  CHECK(r.grid_point == 3);
  CHECK(r.values == std::vector<std::size_t>{1, 0});
  CHECK(r.seed == 2u);
  CHECK(r.label == "count 10 · gain 0.5 · seed 2");
  CHECK(r.folder == "13_count_10_gain_0.5_seed_2");
  CHECK(study.world(13).robots.size() == 10);
  CHECK(study.world(13).seed == 2);
  CHECK(study.kind() == StudyKind::consensus);
  // a row reads back as written, and a row of another study is refused
  StudyRow row;
  row.index = 13;
  row.seed = "2";
  row.metrics.assign(study.metrics().size(), "");
  row.metrics[0] = "10";  // robots, collisions, collided: what every run that did not fail writes
  row.metrics[1] = "0";
  row.metrics[2] = "false";
  row.verdict = "consensus: \"quoted\", with commas";
  const std::string line = study.csv_line(row);
  const StudyRow back = study.parse_csv_line(line);
  CHECK(study.csv_line(back) == line);
  CHECK(back.verdict == row.verdict);
  std::string other = line;
  other.replace(other.find(",10,"), 4, ",20,");
  CHECK_THROWS_AS(study.parse_csv_line(other), std::invalid_argument);
}

TEST_CASE("a grid study with seeds: one row per run, statistics per grid point, shards and a resume write the same") {
  ScratchFolder dir("study-grid");
  const Outcome whole = swarmbox_cli(grid_study(dir / "whole"));
  INFO(whole.err);
  REQUIRE(whole.status == cli::kOk);
  const fs::path out = dir.path() / "whole";
  const std::string csv = read_text(out / "sweep.csv");
  CHECK(count_lines(csv) == 25);
  CHECK(csv.rfind("run,robots[0].count,controller.gain,seed,label,folder,robots,", 0) == 0);
  CHECK(fs::exists(out / "23_count_10_gain_2_seed_4" / "summary.json"));
  CHECK(fs::exists(out / "sweep_heatmap.png"));
  CHECK_FALSE(fs::exists(out / "compare_trajectories.png"));  // 24 runs: too many to overlay
  const std::string stats = read_text(out / "sweep_stats.csv");
  CHECK(count_lines(stats) == 7);

  // the statistics, by hand, from the rows: grid point 4 (count 10, gain 1) is runs 16 … 19
  const std::vector<std::string> times = column(csv, "time_to_consensus");
  std::vector<double> t;
  for (std::size_t i = 16; i < 20; ++i) t.push_back(std::stod(times[i]));
  const double mean = (t[0] + t[1] + t[2] + t[3]) / 4;
  double squares = 0;
  for (double v : t) squares += (v - mean) * (v - mean);
  const double sd = std::sqrt(squares / 3), half = 3.182446305 * sd / 2;
  const auto cell = [&](const char* name) { return std::stod(column(stats, name)[4]); };
  CHECK(cell("time_to_consensus_n") == 4);
  CHECK(cell("time_to_consensus_mean") == doctest::Approx(mean).epsilon(1e-12));
  CHECK(cell("time_to_consensus_std") == doctest::Approx(sd).epsilon(1e-12));
  CHECK(cell("time_to_consensus_min") == *std::min_element(t.begin(), t.end()));
  CHECK(cell("time_to_consensus_ci95_low") == doctest::Approx(mean - half).epsilon(1e-9));
  CHECK(cell("time_to_consensus_ci95_high") == doctest::Approx(mean + half).epsilon(1e-9));
  // all-to-all: λ₂ = N whatever the seed, and the measured rate is the predicted one
  CHECK(cell("lambda2_mean") == doctest::Approx(10));
  CHECK(cell("measured_rate_mean") == doctest::Approx(cell("rate_discrete_mean")).epsilon(1e-6));
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  CHECK(summary["sweep"]["grid_points"][4]["metrics"]["time_to_consensus"]["n"] == 4);
  CHECK(summary["sweep"]["runs"] == 24);

  // two shards, joined
  for (const char* shard : {"0/2", "1/2"}) {
    const Outcome o = swarmbox_cli(grid_study(dir / (std::string("shard") + shard[0]), {"--shard", shard}));
    INFO(o.err);
    REQUIRE(o.status == cli::kOk);
  }
  CHECK(count_lines(read_text(dir.path() / "shard0" / "sweep.csv")) == 13);
  const Outcome merged = swarmbox_cli({"merge", dir / "shard0", dir / "shard1", "--out", dir / "merged"});
  INFO(merged.err);
  REQUIRE(merged.status == cli::kOk);
  for (const char* file : kReproducible) {
    CAPTURE(file);
    CHECK(read_text(dir.path() / "merged" / file) == read_text(out / file));
  }
  CHECK(read_text(dir.path() / "merged" / "07_count_5_gain_1_seed_4" / "trajectory.csv") ==
        read_text(out / "07_count_5_gain_1_seed_4" / "trajectory.csv"));
  // one shard alone is not the study
  const Outcome half_only = swarmbox_cli({"merge", dir / "shard0", "--out", dir / "half"});
  CHECK(half_only.status == cli::kBadInput);
  CHECK(has(half_only.err, "12 of the study's 24 runs are in none of these folders"));
  CHECK_FALSE(fs::exists(dir.path() / "half"));

  // an interrupted study: its journal holds the first runs (and a line torn by the stop)
  const fs::path partial = dir.path() / "resumed.partial";
  fs::create_directories(partial);
  fs::copy_file(out / "study.json", partial / "study.json");
  std::string journal = csv.substr(0, 0);
  std::size_t at = 0;
  for (int line = 0; line < 10; ++line) at = csv.find('\n', at) + 1;
  journal = csv.substr(0, at) + csv.substr(at, 40);  // header, runs 0 … 8, and a torn run 9
  write_text(partial / "sweep.csv", journal);
  for (const char* run : {"00_count_5_gain_0.5_seed_1", "04_count_5_gain_1_seed_1"})
    fs::copy(out / run, partial / run, fs::copy_options::recursive);
  // without --resume it is refused, and kept
  const Outcome refused = swarmbox_cli(grid_study(dir / "resumed"));
  CHECK(refused.status == cli::kBadInput);
  CHECK(has(refused.err, "--resume"));
  std::vector<std::string> resume = grid_study(dir / "resumed", {"--resume"});
  std::erase(resume, std::string("--quiet"));  // -q would keep "resuming: ..." to itself
  const Outcome resumed = swarmbox_cli(resume);
  INFO(resumed.err);
  REQUIRE(resumed.status == cli::kOk);
  // runs 0 and 4 kept their folders; the journal's other seven rows lost theirs and run again
  CHECK(has(resumed.err, "resuming: 2 runs already done"));
  CHECK(has(resumed.err, "run 8's folder"));
  CHECK_FALSE(fs::exists(partial));
  for (const char* file : kReproducible) {
    CAPTURE(file);
    CHECK(read_text(dir.path() / "resumed" / file) == read_text(out / file));
  }
  // resuming a whole study does nothing
  const Outcome again = swarmbox_cli(grid_study(dir / "resumed", {"--resume"}));
  CHECK(again.status == cli::kOk);
  CHECK(has(again.out, "already holds this whole study"));
  // a partial study of other seeds is not resumed as this one
  fs::create_directories(partial);
  fs::copy_file(out / "study.json", partial / "study.json");
  write_text(partial / "sweep.csv", csv.substr(0, csv.find('\n') + 1));
  const Outcome other = swarmbox_cli(grid_study(dir / "resumed", {"--resume"}, "1:3"));
  CHECK(other.status == cli::kBadInput);
  CHECK(has(other.err, "holds another study"));
}

TEST_CASE("a failed run is a row with its error, and the study goes on") {
  ScratchFolder dir("study-failure");
  const Outcome o =
      swarmbox_cli({"sweep", world_path("consensus_convergence_vs_n.yaml"), "--quiet", "--set", "time.duration=0.5",
                    "--vary", "controller.gain=1,1e300", "--summary-only", "--out", dir / "s"});
  INFO(o.err);
  REQUIRE(o.status == cli::kOk);
  CHECK(has(o.err, "1 of 2 runs failed"));
  const std::string csv = read_text(dir.path() / "s" / "sweep.csv");
  const std::vector<std::string> errors = column(csv, "error");
  CHECK(errors[0].empty());
  CHECK(has(errors[1], "numerical blow-up at step"));
  CHECK(column(csv, "folder")[0].empty());  // --summary-only: no run folders
  for (const auto& entry : fs::directory_iterator(dir.path() / "s")) CHECK_FALSE(entry.is_directory());
  const auto summary = nlohmann::json::parse(read_text(dir.path() / "s" / "summary.json"));
  CHECK(summary["sweep"]["failed"] == 1);
  CHECK(summary["sweep"]["grid_points"][1]["failed"] == 1);
}

TEST_CASE("bad study arguments are refused before anything runs") {
  ScratchFolder dir("study-bad");
  const auto refused = [&](std::vector<std::string> extra, const char* says, const char* seeds = "1:4") {
    CAPTURE(says);
    const Outcome o = swarmbox_cli(grid_study(dir / "bad", extra, seeds));
    CHECK(o.status == cli::kBadInput);
    CHECK(has(o.err, says));
    CHECK_FALSE(fs::exists(dir.path() / "bad"));
    CHECK_FALSE(fs::exists(dir.path() / "bad.partial"));
  };
  refused({"--shard", "2/2"}, "--shard 2/2");
  refused({"--shard", "x"}, "must be I/N");
  refused({}, "LAST is below FIRST", "5:1");
  refused({"--vary", "time.dt=0.001,oops"}, "time.dt");
  refused({"--vary", "controller.gain=3,4"}, "controller.gain is varied twice");
}

// Before (issue 50): `1,+1`, `1,(2-1)`, `euler,'euler'`, one network block spelled two ways, and
// `--vary seed=1,2 --seeds 1:2` each ran one sample twice; a world's `sweep: {seeds: [1, 1, 2]}`
// and `expect: {seeds: [1, 1]}` too; a label with '#' was cut at the comment, unsaid.
TEST_CASE("a shard resumes only as itself, a journal resumes, and shards merge, only as they were started") {
  // before: --resume --shard 1/2 into shard 0's folder said "already holds this whole study" and
  // shard 1 never ran; a --summary-only shard merged with a full one, and shards of two --size,
  // mixed runs with and without folders; a shard's missing run folder was "filesystem error"
  // (exit 1); a journal's missing run folder failed after every other run, with advice that looped;
  // a label with a newline made the shards unmergeable; --out s/x/y inside a study left s/x
  ScratchFolder dir("study-parts");
  const auto sweep = [&](const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> args{"sweep", world_path("consensus_graph_path.yaml"), "--quiet", "--set",
                                  "time.duration=1", "--vary", "controller.gain=0.5,1,2,4", "--labels",
                                  "half\nslow,one,two,four", "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return swarmbox_cli(args);
  };
  REQUIRE(sweep(dir / "whole", {}).status == cli::kOk);
  REQUIRE(sweep(dir / "s0", {"--shard", "0/2"}).status == cli::kOk);
  const std::string shard0 = read_text(dir.path() / "s0" / "sweep.csv");
  Outcome o = sweep(dir / "s0", {"--shard", "1/2", "--resume"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "shard is \"0/2\" there and \"1/2\" here"));
  CHECK(read_text(dir.path() / "s0" / "sweep.csv") == shard0);

  const auto merge = [&](const fs::path& other) {
    fs::remove_all(dir.path() / "m");
    return swarmbox_cli({"merge", dir / "s0", other.string(), "--out", dir / "m", "--quiet"});
  };
  REQUIRE(sweep(dir / "lean", {"--shard", "1/2", "--summary-only"}).status == cli::kOk);
  o = merge(dir / "lean");
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "run_outputs.folders is true there and false here"));
  CHECK_FALSE(fs::exists(dir.path() / "m"));
  REQUIRE(sweep(dir / "small", {"--shard", "1/2", "--size", "640x480"}).status == cli::kOk);
  o = merge(dir / "small");
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "run_outputs.size is \"1280x720\" there and \"640x480\" here"));
  REQUIRE(sweep(dir / "s1", {"--shard", "1/2"}).status == cli::kOk);
  o = merge(dir / "s1");
  INFO(o.err);
  REQUIRE(o.status == cli::kOk);  // the newline label too
  CHECK(read_text(dir.path() / "m" / "sweep.csv") == read_text(dir.path() / "whole" / "sweep.csv"));
  // a row of a shard that keeps run folders, its folder cell blanked: refused, not merged without it
  fs::copy(dir.path() / "s1", dir.path() / "s1b", fs::copy_options::recursive);
  {
    std::string rows = read_text(dir.path() / "s1b" / "sweep.csv");
    const std::size_t cell = rows.find(",1_one,");
    REQUIRE(cell != std::string::npos);
    write_text(dir.path() / "s1b" / "sweep.csv", rows.replace(cell, 7, ",,"));
  }
  o = merge(dir / "s1b");
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "its row names no folder"));
  CHECK_FALSE(fs::exists(dir.path() / "m"));
  fs::remove_all(dir.path() / "s1" / "1_one");
  o = merge(dir / "s1");
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "lacks 1_one/, the folder of run 1"));
  CHECK_FALSE(fs::exists(dir.path() / "m"));

  // a journal: runs 0 … 2 done, run 1's folder lost
  const fs::path partial = dir.path() / "j.partial";
  fs::create_directories(partial);
  nlohmann::json started = nlohmann::json::parse(read_text(dir.path() / "s0" / "study.json"));
  started.erase("shard");
  write_text(partial / "study.json", started.dump(2) + "\n");
  const std::string csv = read_text(dir.path() / "whole" / "sweep.csv");
  // header and runs 0 … 2, run 0's folder cell blanked (its folder is there): run 0 runs again
  std::string journal = csv.substr(0, csv.find("\n3,") + 1);
  journal.replace(journal.find(",0_half_slow,"), 13, ",,");
  write_text(partial / "sweep.csv", journal);
  for (const char* run : {"0_half_slow", "2_two"})
    fs::copy(dir.path() / "whole" / run, partial / run, fs::copy_options::recursive);
  write_text(partial / "2_two" / "summary.json", "");  // cut short: the end would fail to read it
  o = sweep(dir / "j", {"--resume", "--summary-only"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "started with other options (run_outputs.folders is true there and false here)"));
  std::vector<std::string> resume{"--resume"};
  o = sweep(dir / "j", resume);
  INFO(o.err);
  REQUIRE(o.status == cli::kOk);
  CHECK(read_text(dir.path() / "j" / "sweep.csv") == csv);
  CHECK(fs::exists(dir.path() / "j" / "1_one" / "trajectory.csv"));
  CHECK(read_text(dir.path() / "j" / "2_two" / "summary.json") == read_text(dir.path() / "whole" / "2_two" / "summary.json"));

  // refused before any folder is made
  o = sweep(dir.path() / "whole" / "x" / "y", {});
  CHECK(o.status == cli::kBadInput);
  CHECK_FALSE(fs::exists(dir.path() / "whole" / "x"));
  o = sweep(dir.path() / "new" / "deeper", {"--size", "10x10"});
  CHECK(o.status == cli::kBadInput);
  CHECK_FALSE(fs::exists(dir.path() / "new"));
}

TEST_CASE("a hand-edited row is refused by its column's kind, a report reads labels with newlines, refuses a comparison") {
  // before: merge and --resume took a seed cell changed in a study without a seed list, a blanked
  // collisions cell and a count of 1.5; csv_field left a label's \r bare; report of a study whose
  // labels hold a newline exited 2 ("a row of sweep.csv has 4 fields"); report of a run folder
  // missing two of its figures said nothing and left them out
  ScratchFolder dir("study-cells");
  const auto sweep = [&](const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> args{"sweep", world_path("consensus_graph_path.yaml"), "--quiet", "--set",
                                  "time.duration=1", "--vary", "controller.gain=0.5,1", "--labels", "half\nslow,one",
                                  "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return swarmbox_cli(args);
  };
  REQUIRE(sweep(dir / "s0", {"--shard", "0/2"}).status == cli::kOk);
  REQUIRE(sweep(dir / "s1", {"--shard", "1/2"}).status == cli::kOk);
  const std::string csv = read_text(dir.path() / "s1" / "sweep.csv");
  const std::vector<std::string> header = split_csv_line(csv.substr(0, csv.find('\n')));
  const auto edited = [&](const std::string& name, const std::string& cell) {
    const std::size_t at = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    REQUIRE(at < header.size());
    const std::size_t start = csv.find("\n1,") + 1;
    std::vector<std::string> row = split_csv_line(csv.substr(start, csv.find('\n', start) - start));
    row[at] = cell;
    std::string line;
    for (const std::string& f : row) line += (line.empty() ? "" : ",") + csv_field(f);
    fs::remove_all(dir.path() / "e");
    fs::copy(dir.path() / "s1", dir.path() / "e", fs::copy_options::recursive);
    write_text(dir.path() / "e" / "sweep.csv", csv.substr(0, start) + line + "\n");
    fs::remove_all(dir.path() / "m");
    return swarmbox_cli({"merge", dir / "s0", dir / "e", "--out", dir / "m", "--quiet"});
  };
  for (const auto& [name, cell, said] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"seed", "7", "has seed 7, this study's"},
           {"collisions", "", "column collisions: blank"},
           {"collisions", "1.5", "'1.5' is not a count"},
           {"robots", "-4", "'-4' is not a count"},
           {"converged", "", "column converged: blank"},
           {"collided", "yes", "'yes' is not true or false"}}) {
    const Outcome o = edited(name, cell);
    INFO(name << " = '" << cell << "': " << o.err);
    CHECK(o.status == cli::kBadInput);
    CHECK(has(o.err, said));
    CHECK_FALSE(fs::exists(dir.path() / "m"));
  }
  // the same row untouched merges: the check refuses edits, not what a run writes
  Outcome o = edited("label", "one");
  INFO(o.err);
  REQUIRE(o.status == cli::kOk);

  CHECK(csv_field("a\rb") == "\"a\rb\"");
  const CsvRecords records = split_csv_records("h\n1,\"a\nb\",c\n2,d\n3,torn");
  REQUIRE(records.records.size() == 3);
  CHECK(records.records[1].text == "1,\"a\nb\",c");
  CHECK(records.records[2].line == 4);
  CHECK(records.unterminated == "3,torn");

  o = swarmbox_cli({"report", dir / "m", "--out", dir / "study.html"});
  INFO(o.err);
  CHECK(o.status == cli::kOk);
  CHECK(has(read_text(dir.path() / "study.html"), "half"));
  // a run folder whose marker lists figures it no longer holds: refused, naming them
  fs::copy(dir.path() / "m" / "1_one", dir.path() / "run", fs::copy_options::recursive);
  REQUIRE(fs::remove(dir.path() / "run" / "trajectories.png"));
  REQUIRE(fs::remove(dir.path() / "run" / "disagreement.png"));
  o = swarmbox_cli({"report", dir / "run", "--out", dir / "run.html"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "are missing"));
  CHECK(has(o.err, "trajectories.png"));
  CHECK_FALSE(fs::exists(dir.path() / "run.html"));
  // a comparison is not a run whose world.yaml went missing: it is said what it is, and what to give
  REQUIRE(swarmbox_cli({"compare", (dir.path() / "m" / "0_half_slow").string(), (dir.path() / "m" / "1_one").string(),
                        "--out", dir / "cmp", "-q"})
              .status == cli::kOk);
  o = swarmbox_cli({"report", dir / "cmp", "--out", dir / "cmp.html"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "a comparison (swarmbox compare's output)"));
  CHECK(has(o.err, "1_one"));
  CHECK_FALSE(has(o.err, "world.yaml"));
  CHECK_FALSE(fs::exists(dir.path() / "cmp.html"));
}

TEST_CASE("one sample is counted once, however its value is spelled") {
  ScratchFolder dir("study-identity");
  const auto sweep = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"sweep", world_path("consensus_graph_path.yaml"), "--quiet", "--set",
                                  "time.duration=1", "--out", dir / "s"};
    args.insert(args.end(), extra.begin(), extra.end());
    return swarmbox_cli(args);
  };
  for (const std::vector<std::string>& twice :
       {std::vector<std::string>{"--vary", "controller.gain=1,+1"}, {"--vary", "controller.gain=1,(2-1)"},
        {"--vary", "controller.gain=0.5,5e-1"}, {"--vary", "physics=euler,'euler'"},
        {"--vary", "network={type: graph, named: path},{named: path, type: graph}"},
        {"--vary", "controller.gain=1,2", "--vary", "physics=euler,\"euler\""}}) {
    CAPTURE(twice.back());
    const Outcome o = sweep(twice);
    CHECK(o.status == cli::kBadInput);
    CHECK((has(o.err, "are the same world with the same seed") || has(o.err, "is given twice")));
    CHECK_FALSE(fs::exists(dir.path() / "s"));
  }
  Outcome o = sweep({"--vary", "seed=1,2", "--seeds", "1:2"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "vary the seed or give seeds, not both"));
  o = sweep({"--vary", "name=leader #1,leader #2"});
  CHECK(o.status == cli::kBadInput);
  CHECK(has(o.err, "'#1' is a comment"));
  // quoted, the labels are whole, and two different worlds
  o = sweep({"--vary", "name=\"leader #1\",\"leader #2\""});
  CHECK(o.status == 0);
  std::string second_world;  // the second run's world as it ran
  for (const auto& entry : fs::directory_iterator(dir.path() / "s"))
    if (entry.path().filename().string().rfind("1_", 0) == 0) second_world = read_text(entry.path() / "world.yaml");
  CHECK(has(second_world, "leader #2"));
  // seeds written twice in a world
  const std::string base = read_text(world_path("consensus_graph_path.yaml"));
  const std::string plain = base.substr(0, base.find("expect:"));
  CHECK(has(world_error_of(plain + "sweep: {key: controller.gain, values: [1, 2], seeds: [1, 1, 2]}\n").what(),
            "seed 1 is given twice"));
  CHECK(has(world_error_of(plain + "expect: {seeds: [1, 1], checks: [{consensus: {within: 15}}]}\n").what(),
            "seed 1 is given twice"));
}

TEST_CASE("the example studies: consensus time falls like 1/N, a short radius fragments the flock") {
  {
    const World w = lab_world("study_consensus_time_vs_n.yaml");
    REQUIRE(w.sweep);
    CHECK(w.sweep->seeds.size() == 30);
    StudySpec spec = *w.sweep;
    spec.seeds = {1, 2, 3};
    const Sweep sweep = run_sweep(world_path("study_consensus_time_vs_n.yaml"), {}, spec);
    std::vector<StudyRow> rows;
    for (const SweepRow& r : sweep.rows) rows.push_back(r.row);
    const auto stats = grid_statistics(*sweep.study, rows);
    REQUIRE(stats.size() == 5);
    for (std::size_t g = 1; g < stats.size(); ++g) {
      const double n0 = std::stod(spec.axes[0].values[g - 1]), n1 = std::stod(spec.axes[0].values[g]);
      const Spread& before = *stats[g - 1].find(*sweep.study, "time_to_consensus");
      const Spread& after = *stats[g].find(*sweep.study, "time_to_consensus");
      REQUIRE(after.n == 3);
      // rate N (all-to-all, k = 1): the time scales as 1/N, give or take the starts' spread
      CHECK(after.mean * n1 == doctest::Approx(before.mean * n0).epsilon(0.15));
    }
    // Before (issue 43): the subtitle read "n = k/3: over the k that reached it", a template, when
    // every seed reached it at every point; the table's ± said not what it was
    bool said = false, template_left = false;
    const std::vector<Figure> figures = study_figures(*sweep.study, stats, 1280, 720);  // kept: the loop reads into it
    for (const VectorItem& item : figures.front().list.vector_items())
      if (const auto* t = std::get_if<TextItem>(&item)) {
        said = said || has(t->text, "mean and 95% interval over n = 3 runs at every point");
        template_left = template_left || has(t->text, "n = k/");
      }
    CHECK(said);
    CHECK_FALSE(template_left);
    CHECK(has(study_table_note(*sweep.study), "the mean over the grid point's 3 seeds ± the half-width of its 95% interval"));
  }
  {
    const World w = lab_world("study_flocking_fragmentation.yaml");
    REQUIRE(w.sweep);
    CHECK(w.sweep->axes.size() == 2);
    CHECK(w.sweep->seeds.size() == 20);
    StudySpec spec = *w.sweep;
    spec.seeds = {1, 2};
    const Sweep sweep = run_sweep(world_path("study_flocking_fragmentation.yaml"), {}, spec);
    std::vector<StudyRow> rows;
    for (const SweepRow& r : sweep.rows) rows.push_back(r.row);
    const auto stats = grid_statistics(*sweep.study, rows);
    REQUIRE(stats.size() == 16);
    // rho = 1.5 (the first four grid points) fragments every flock; rho = 4.5 (the last four) none
    for (std::size_t g = 0; g < 4; ++g) CHECK(stats[g].find(*sweep.study, "fragmented")->mean == 1.0);
    for (std::size_t g = 12; g < 16; ++g) CHECK(stats[g].find(*sweep.study, "fragmented")->mean == 0.0);
    // two seeds make wide t intervals (t = 12.7): what cannot be negative stops at 0, the rest does not
    bool clipped = false;
    for (const GridPointStats& point : stats)
      for (const char* name : {"final_components", "cohesion_radius", "min_separation", "collisions"}) {
        const Spread& s = *point.find(*sweep.study, name);
        if (!std::isfinite(s.low)) continue;
        CHECK(s.low >= 0.0);
        const double half = (s.high - s.mean);
        clipped = clipped || (s.low == 0.0 && s.mean - half < 0.0);
      }
    CHECK(clipped);  // some interval was cut, so the check above could fail
  }
}
