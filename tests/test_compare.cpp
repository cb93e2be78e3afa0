// Comparing runs: run folders read back, `swarmbox compare`, and sweeps that keep every variant's
// outputs, sweep any YAML value and draw categorical values as categories.
#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "support.hpp"
#include "swarmbox/render/compare_figures.hpp"
#include "swarmbox/study/compare.hpp"
#include "swarmbox/study/sweep.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

}  // namespace

TEST_CASE("--vary splits values at the commas outside brackets, braces and quotes") {
  const SweepSpec points = parse_vary("obstacles[0].center=[3,3],[5, 5]");
  CHECK(points.key == "obstacles[0].center");
  CHECK(points.values == std::vector<std::string>{"[3,3]", "[5, 5]"});
  const SweepSpec blocks = parse_vary("network={type: graph, named: path},{type: graph, named: star}", "path,star");
  CHECK(blocks.values == std::vector<std::string>{"{type: graph, named: path}", "{type: graph, named: star}"});
  CHECK(blocks.labels == std::vector<std::string>{"path", "star"});
  CHECK(parse_vary("name='a, b',c").values == std::vector<std::string>{"'a, b'", "c"});
  CHECK_THROWS_WITH_AS(parse_vary("obstacles[0].center=[3,3"), doctest::Contains("unclosed"), WorldError);
  CHECK_THROWS_WITH_AS(parse_vary("x=1,,2"), doctest::Contains("empty value"), WorldError);
  CHECK_THROWS_WITH_AS(parse_vary("x=1,2", "one"), doctest::Contains("1 labels for 2 values"), WorldError);
}

TEST_CASE("variant folders are numbered in order and named by their labels, file-safe") {
  CHECK(variant_folder(0, 3, "path") == "0_path");
  CHECK(variant_folder(3, 12, "[3, 3]") == "03_3_3");
  CHECK(variant_folder(1, 2, "{type: graph, named: star}") == "1_type_graph_named_star");
  CHECK(variant_folder(0, 1, "///") == "0_value");
  CHECK(variant_folder(0, 1, "0.05") == "0_0.05");
}

TEST_CASE("a world's sweep may list whole blocks, with labels") {
  const World w = world_from_yaml(R"(name: graphs
time: {dt: 0.01, duration: 1}
physics: euler
robots: [{model: single_integrator, radius: 0, position: [[0, 0], [1, 0], [0, 1], [1, 1]]}]
network: {type: complete}
controller: {type: consensus}
sweep:
  key: network
  values: [{type: graph, named: path}, {type: graph, named: star}]
  labels: [path, star]
)");
  REQUIRE(w.sweep);
  CHECK(w.sweep->axes[0].values == std::vector<std::string>{"{type: graph, named: path}", "{type: graph, named: star}"});
  CHECK(w.sweep->axes[0].labels == std::vector<std::string>{"path", "star"});
  CHECK_THROWS_WITH_AS(world_from_yaml(R"(time: {dt: 0.01, duration: 1}
robots: [{model: single_integrator, position: [0, 0]}]
sweep: {key: seed, values: [1, 2], labels: [one]}
)"),
                       doctest::Contains("sweep.labels"), WorldError);
}

TEST_CASE("a run folder reads back: the world as run, the summary, the trajectory and the metrics") {
  ScratchFolder dir("read-back");
  const Outcome o = swarmbox_cli(
      {"run", world_path("consensus_graph_star.yaml"), "--out", dir / "star", "--quiet", "--set", "time.duration=5"});
  REQUIRE(o.status == cli::kOk);
  const RunOnDisk run = read_run_folder(dir.path() / "star");
  CHECK(run.world.time.duration == 5);  // world.yaml holds the overridden world
  CHECK(run.world.sets == std::vector<std::string>{});
  CHECK(has(read_text(dir.path() / "star" / "world.yaml"), "--set time.duration=5"));
  REQUIRE(run.record.robots() == 4);
  CHECK(run.record.samples() <= 2000);
  CHECK(run.record.time.front() == 0.0);
  CHECK(run.record.time.back() == doctest::Approx(5.0));
  // the last sample is the final state of summary.json, to float precision
  const auto& final0 = run.summary["robots"]["list"][0]["final"];
  const std::size_t last = run.record.at(run.record.samples() - 1, 0);
  CHECK(run.record.x[last] == doctest::Approx(final0["x"].get<double>()).epsilon(1e-6));
  REQUIRE(run.metrics.count("disagreement"));
  CHECK(run.metrics.at("t").size() == run.metrics.at("disagreement").size());
  CHECK(run.metrics.at("disagreement").front() > run.metrics.at("disagreement").back());

  fs::remove(dir.path() / "star" / "world.yaml");
  CHECK_THROWS_WITH_AS(read_run_folder(dir.path() / "star"), doctest::Contains("world.yaml: missing"),
                       std::invalid_argument);
}

TEST_CASE("compare draws runs together, runs of different laws included") {
  ScratchFolder dir("compare");
  for (const char* graph : {"star", "path"})
    REQUIRE(swarmbox_cli({"run", world_path(std::string("consensus_graph_") + graph + ".yaml"), "--out", dir / graph,
                          "--quiet", "--no-plots", "--set", "time.duration=6"})
                .status == cli::kOk);
  const Outcome o =
      swarmbox_cli({"compare", dir / "star", dir / "path", "--out", dir / "both", "--labels", "star graph,path graph"});
  INFO(o.err);
  REQUIRE(o.status == cli::kOk);
  CHECK(listing(dir.path() / "both") == std::vector<std::string>{".swarmbox-folder", "compare_disagreement.png", "compare_positions.png",
                                                                 "compare_trajectories.png", "compare_velocities.png",
                                                                 "summary.json"});
  const auto summary = nlohmann::json::parse(read_text(dir.path() / "both" / "summary.json"));
  CHECK(summary["comparison"]["kind"] == "consensus");
  CHECK(summary["comparison"]["runs"][1]["label"] == "path graph");

  // the overlay's legend names the runs and each run's predicted rate
  const std::vector<RunOnDisk> runs{read_run_folder(dir.path() / "star"), read_run_folder(dir.path() / "path")};
  const auto figures = compare_figures(runs, {"star", "path"}, 1280, 720);
  REQUIRE(figures.size() == 4);
  CHECK(figures[3].file == "compare_disagreement.png");

  REQUIRE(swarmbox_cli({"run", world_path("flocking_r1_5.yaml"), "--out", dir / "flock", "--quiet", "--no-plots",
                        "--set", "time.duration=1"})
              .status == cli::kOk);
  // before: "cannot compare runs of different kinds". Now what they share is drawn, with a note,
  // and each legend entry names its law
  const Outcome mixed = swarmbox_cli({"compare", dir / "star", dir / "flock", "--out", dir / "mixed"});
  INFO(mixed.err);
  CHECK(mixed.status == cli::kOk);
  CHECK(listing(dir.path() / "mixed") == std::vector<std::string>{".swarmbox-folder", "compare_positions.png", "compare_trajectories.png",
                                                                  "compare_velocities.png", "summary.json"});
  const auto mixed_summary = nlohmann::json::parse(read_text(dir.path() / "mixed" / "summary.json"));
  CHECK(mixed_summary["comparison"]["kind"] == "mixed");
  CHECK(mixed_summary["comparison"]["runs"][0]["label"] == "star (consensus)");
  CHECK(mixed_summary["comparison"]["runs"][1]["controller"] == "flocking");
  const Outcome miscounted = swarmbox_cli({"compare", dir / "star", dir / "path", "--out", dir / "x", "--labels", "a"});
  CHECK(miscounted.status == cli::kBadInput);
  CHECK(has(miscounted.err, "1 labels for 2 runs"));
}

TEST_CASE("a sweep over graph blocks keeps each run's outputs and shows categories by name") {
  ScratchFolder dir("sweep-graphs");
  const Outcome o =
      swarmbox_cli({"sweep", world_path("consensus_graph_star.yaml"), "--set", "time.duration=4", "--vary",
                    "network={type: graph, named: path},{type: graph, named: star},{type: graph, named: empty}",
                    "--labels", "path,star,empty graph", "--out", dir / "graphs"});
  INFO(o.err);
  REQUIRE(o.status == cli::kOk);
  const fs::path out = dir.path() / "graphs";
  for (const char* run : {"0_path", "1_star", "2_empty_graph"}) {
    CAPTURE(run);
    for (const char* file : {"summary.json", "trajectory.csv", "world.yaml", "trajectories.png", "metrics.csv"})
      CHECK_MESSAGE(fs::exists(out / run / file), file);
  }
  CHECK(has(read_text(out / "report.html"), "href=\"0_path/report.html\""));
  for (const char* file :
       {"sweep.csv", "sweep.png", "summary.json", "world.yaml", "report.html", "compare_trajectories.png",
        "compare_positions.png", "compare_velocities.png", "compare_disagreement.png"})
    CHECK_MESSAGE(fs::exists(out / file), file);
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  CHECK(summary["sweep"]["study"]["axes_drawn"][0]["axis"] == "categorical");
  CHECK(summary["sweep"]["grid_points"][2]["label"] == "empty graph");
  const std::string csv = read_text(out / "sweep.csv");
  CHECK(has(csv, "0,\"{type: graph, named: path}\",0,path,0_path,4,"));
  // the table prints the key whole, and the labels
  CHECK(has(o.out, "network"));
  CHECK(has(o.out, "empty graph"));

  // a second sweep into the folder replaces it whole; a bad value replaces nothing
  const std::string before = read_text(out / "sweep.csv");
  const Outcome bad =
      swarmbox_cli({"sweep", world_path("consensus_graph_star.yaml"), "--quiet", "--vary",
                    "network={type: graph, named: path},{type: graph, named: nonesuch}", "--out", dir / "graphs"});
  CHECK(bad.status == cli::kBadInput);
  CHECK(read_text(out / "sweep.csv") == before);
}

TEST_CASE("a sweep over points: a key holding a point (x, y) sweeps, each variant in its folder") {
  ScratchFolder dir("sweep-points");
  const Outcome o = swarmbox_cli({"sweep", world_path("single_integrator_point_obstacle.yaml"), "--vary",
                                  "obstacles[0].center=[3,3],[5,5]", "--out", dir / "points"});
  INFO(o.err);
  REQUIRE(o.status == cli::kOk);
  const RunOnDisk second = read_run_folder(dir.path() / "points" / "1_5_5");
  CHECK(second.world.obstacles[0].center.x == 5);
  CHECK(second.world.obstacles[0].center.y == 5);
  CHECK(has(o.out, "obstacles[0].center"));
}

TEST_CASE("the lab's comparisons: four graphs, three obstacle radii, two starting headings") {
  SUBCASE("four graphs: each decay at its predicted rate, the path too slow to finish in 12 s") {
    const World base = lab_world("consensus_four_graphs.yaml");
    const Sweep sweep = run_sweep(world_path("consensus_four_graphs.yaml"), {}, *base.sweep);
    REQUIRE(sweep.rows.size() == 4);
    CHECK_FALSE(sweep.numeric);
    const double lambda2[] = {4, 2, 1, 2 - std::sqrt(2.0)};
    for (std::size_t k = 0; k < 4; ++k) {
      const ConsensusOutcome& c = *sweep.rows[k].result.consensus;
      CAPTURE(sweep.rows[k].label);
      CHECK(c.graph.algebraic_connectivity == doctest::Approx(lambda2[k]).epsilon(1e-9));
      REQUIRE(c.measured_rate);
      CHECK(*c.measured_rate == doctest::Approx(c.predicted.rate_discrete).epsilon(1e-3));
      CHECK(c.rate_comparable());
    }
    for (std::size_t k = 0; k < 3; ++k) CHECK(sweep.rows[k].result.consensus->time_to_consensus);
    CHECK_FALSE(sweep.rows[3].result.consensus->time_to_consensus);  // drawn as "never"
  }
  SUBCASE("obstacle radius: the bigger the obstacle, the farther from the goal the unicycle rests") {
    const World base = lab_world("unicycle_obstacle_radius.yaml");
    const Sweep sweep = run_sweep(world_path("unicycle_obstacle_radius.yaml"), {}, *base.sweep);
    REQUIRE(sweep.rows.size() == 3);
    CHECK(sweep.numeric);
    CHECK(sweep.rows[0].result.navigation->max_final_distance() == doctest::Approx(0.389).epsilon(0.01));
    for (std::size_t k = 1; k < 3; ++k) {
      CHECK(sweep.rows[k].world.obstacles[0].radius > sweep.rows[k - 1].world.obstacles[0].radius);
      CHECK(sweep.rows[k].result.navigation->max_final_distance() >
            sweep.rows[k - 1].result.navigation->max_final_distance());
    }
    for (const SweepRow& row : sweep.rows) CHECK(row.result.collisions.episodes == 0);
  }
  SUBCASE("heading: pi/4 and pi, both ending 0.115 m from the goal") {
    const World base = lab_world("unicycle_heading_start.yaml");
    const Sweep sweep = run_sweep(world_path("unicycle_heading_start.yaml"), {}, *base.sweep);
    REQUIRE(sweep.rows.size() == 2);
    CHECK(sweep.rows[0].world.robots[0].init.heading == doctest::Approx(M_PI / 4).epsilon(1e-15));
    CHECK(sweep.rows[1].world.robots[0].init.heading == doctest::Approx(M_PI).epsilon(1e-15));
    for (const SweepRow& row : sweep.rows) {
      CHECK(row.result.navigation->all_reached());
      CHECK(row.result.navigation->max_final_distance() == doctest::Approx(0.115).epsilon(0.01));
    }
  }
}
