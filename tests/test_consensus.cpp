// Consensus against theory: spectra of the lab's graphs, meeting points, decay rates, the two
// forms of the law, repulsion, directed graphs, and the radius network's neighbour search.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "support.hpp"
#include "swarmbox/analysis/expectations.hpp"
#include "swarmbox/analysis/spectral.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/sim/adjacency.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/study/sweep.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

const std::vector<std::string> kConnectedUndirected = {"consensus_graph_complete.yaml", "consensus_graph_cycle.yaml",
                                                       "consensus_graph_path.yaml",     "consensus_graph_star.yaml",
                                                       "consensus_all_to_all_5.yaml",   "consensus_all_to_all_50.yaml",
                                                       "consensus_all_to_all_100.yaml"};

GraphAnalysis named(const std::string& name, std::size_t n, bool directed = false) {
  const std::string yaml =
      "name: g\ntime: {dt: 0.01, duration: 1}\nphysics: euler\nrobots:\n  - {model: single_integrator, "
      "radius: 0, count: " +
      std::to_string(n) +
      ", position: {uniform: {min: [0, 0], max: [1, 1]}}}\n"
      "network: {type: graph, directed: " +
      (directed ? "true" : "false") + ", named: " + name + "}\ncontroller: {type: consensus}\n";
  const World world = world_from_yaml(yaml, "g.yaml");
  return analyze_graph(adjacency_matrix(*world.network, initial_state(world)), directed);
}

Vec2 initial_mean(const World& w) {
  Vec2 m;
  for (const Robot& r : w.robots) m += r.init.position;
  return (1.0 / static_cast<double>(w.robots.size())) * m;
}

}  // namespace

TEST_CASE("algebraic connectivity of the lab graphs matches theory") {
  for (std::size_t n : {2, 4, 7, 20}) CHECK(named("complete", n).algebraic_connectivity == doctest::Approx(double(n)));
  CHECK(named("cycle", 4).algebraic_connectivity == doctest::Approx(2.0));
  CHECK(named("path", 4).algebraic_connectivity == doctest::Approx(2.0 - std::sqrt(2.0)));
  CHECK(named("star", 4).algebraic_connectivity == doctest::Approx(1.0));
  const GraphAnalysis pairs =
      analyze_graph(adjacency_matrix(*lab_world("consensus_graph_two_pairs.yaml").network,
                                     initial_state(lab_world("consensus_graph_two_pairs.yaml"))),
                    false);
  CHECK(pairs.algebraic_connectivity == doctest::Approx(0.0));
  REQUIRE(pairs.components.size() == 2);
  CHECK(pairs.components[0] == std::vector<int>{0, 1});
  CHECK(pairs.components[1] == std::vector<int>{2, 3});
  // every row of L sums to zero, and D holds what each robot hears
  const GraphAnalysis star = named("star", 4);
  CHECK(star.laplacian.rowwise().sum().cwiseAbs().maxCoeff() < 1e-12);
  CHECK(star.degree(0, 0) == 3.0);
  CHECK(star.degree(1, 1) == 1.0);
}

TEST_CASE("a directed cycle has the eigenvalues of 1 minus the fourth roots of unity") {
  const GraphAnalysis g = named("cycle", 4, true);
  REQUIRE(g.eigenvalues.size() == 4);
  CHECK(std::abs(g.eigenvalues[0]) < 1e-12);
  CHECK(g.eigenvalues[1].real() == doctest::Approx(1.0));
  CHECK(std::abs(g.eigenvalues[1].imag()) == doctest::Approx(1.0));
  CHECK(g.eigenvalues[3].real() == doctest::Approx(2.0));
  CHECK(g.spanning_tree);
  CHECK(g.components.size() == 1);
}

TEST_CASE("connected undirected graphs meet at the initial mean within 1e-9") {
  for (const std::string& file : kConnectedUndirected) {
    CAPTURE(file);
    const World world = lab_world(file);
    const RunResult r = simulate(world);
    REQUIRE(r.consensus.has_value());
    const Vec2 mean = initial_mean(world);
    CHECK(norm(r.consensus->final_centroid - mean) < 1e-9);
    for (std::size_t i = 0; i < r.final.size(); ++i) CHECK(norm(r.final.position(i) - mean) < 1e-6);
    CHECK(r.consensus->predicted.kind == ConsensusPrediction::Kind::point);
    CHECK(norm(r.consensus->predicted.points[0] - mean) < 1e-12);
  }
}

TEST_CASE("the measured decay rate is within 5 percent of the predicted one on every connected lab graph") {
  for (const std::string& file : kConnectedUndirected) {
    CAPTURE(file);
    const World world = lab_world(file);
    const RunResult r = simulate(world);
    REQUIRE(r.consensus->measured_rate.has_value());
    const double predicted = r.consensus->predicted.rate_discrete;
    CHECK(std::abs(*r.consensus->measured_rate - predicted) < 0.05 * predicted);
    // and the discrete rate is the continuous λ₂ rate to first order in dt·λ
    const double k_lambda = r.consensus->predicted.rate_continuous;
    CHECK(k_lambda == doctest::Approx(r.consensus->graph.algebraic_connectivity));
    CHECK(std::abs(predicted - k_lambda) < 0.06 * k_lambda);
  }
}

TEST_CASE("disconnected pairs each meet at their own mean") {
  const World world = lab_world("consensus_graph_two_pairs.yaml");
  const RunResult r = simulate(world);
  REQUIRE(r.consensus->predicted.kind == ConsensusPrediction::Kind::per_component);
  const auto& p = world.robots;
  const Vec2 a = 0.5 * (p[0].init.position + p[1].init.position), b = 0.5 * (p[2].init.position + p[3].init.position);
  CHECK(norm(r.final.position(0) - a) < 1e-9);
  CHECK(norm(r.final.position(1) - a) < 1e-9);
  CHECK(norm(r.final.position(2) - b) < 1e-9);
  CHECK(norm(r.final.position(3) - b) < 1e-9);
}

TEST_CASE("a digraph with a spanning tree meets at the point its left null vector predicts") {
  // the leader: every robot ends where robot 0 started
  const World leader = lab_world("consensus_digraph_leader.yaml");
  const RunResult r = simulate(leader);
  REQUIRE(r.consensus->predicted.kind == ConsensusPrediction::Kind::point);
  CHECK(norm(r.consensus->predicted.points[0] - leader.robots[0].init.position) < 1e-12);
  for (std::size_t i = 0; i < 4; ++i) CHECK(norm(r.final.position(i) - leader.robots[0].init.position) < 1e-9);

  // a weighted directed cycle: wᵀL = 0 and the run ends at Σ w_i p_i(0)
  const World cycle = world_from_yaml(R"(name: weighted digraph
time: {dt: 0.01, duration: 60}
physics: euler
robots:
  - {model: single_integrator, radius: 0, position: [[0, 0], [4, 1], [3, 5], [-1, 3]]}
network: {type: graph, directed: true, edges: [[0, 3], [1, 0], [2, 1], [3, 2], [1, 2]], weights: [1, 2, 0.5, 3, 1]}
controller: {type: consensus}
)",
                                      "weighted.yaml");
  const RunResult rc = simulate(cycle);
  const GraphAnalysis& g = rc.consensus->graph;
  REQUIRE(g.consensus_weights.has_value());
  CHECK((g.consensus_weights->transpose() * g.laplacian).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(g.consensus_weights->sum() == doctest::Approx(1.0));
  Vec2 expected;
  for (std::size_t i = 0; i < 4; ++i)
    expected += (*g.consensus_weights)[static_cast<Eigen::Index>(i)] * cycle.robots[i].init.position;
  CHECK(norm(rc.consensus->final_centroid - expected) < 1e-8);
  CHECK(rc.consensus->point_error < 1e-8);
}

TEST_CASE("a digraph without a rooted spanning tree reaches no consensus and the summary says so") {
  const RunResult r = simulate(lab_world("consensus_digraph_two_roots.yaml"));
  CHECK_FALSE(r.consensus->graph.spanning_tree);
  CHECK(r.consensus->predicted.kind == ConsensusPrediction::Kind::none);
  CHECK(r.consensus->final_disagreement > 1.0);
  CHECK_FALSE(r.consensus->time_to_consensus.has_value());
  CHECK(r.consensus->predicted.explanation.find("no consensus") != std::string::npos);
}

TEST_CASE("the sum form and the Laplacian form give identical trajectories") {
  for (const std::string& file : {std::string("consensus_graph_star.yaml"), std::string("consensus_digraph_cycle.yaml"),
                                  std::string("consensus_all_to_all_50.yaml")}) {
    CAPTURE(file);
    StateLog sum, laplacian;
    run_logged(lab_world(file, {parse_override("controller.form=sum")}), sum);
    run_logged(lab_world(file, {parse_override("controller.form=laplacian")}), laplacian);
    REQUIRE(sum.states.size() == laplacian.states.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < sum.states.size(); ++k)
      for (std::size_t i = 0; i < sum.states[k].size(); ++i)
        worst = std::max(worst, norm(sum.states[k].position(i) - laplacian.states[k].position(i)));
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("repulsion keeps the robots apart while the group stays together") {
  for (const char* physics : {"euler", "box2d"}) {
    CAPTURE(physics);
    const World world =
        lab_world("consensus_all_to_all_5_repulsion.yaml", {parse_override(std::string("physics=") + physics)});
    const RunResult r = simulate(world);
    CHECK(r.collisions.episodes == 0);
    CHECK(r.collisions.closest_robot_robot.clearance > 0.0);
    // together: every robot ends within a metre of the preserved centroid
    for (std::size_t i = 0; i < r.final.size(); ++i) CHECK(norm(r.final.position(i) - initial_mean(world)) < 1.0);
    CHECK(norm(r.consensus->final_centroid - initial_mean(world)) < 1e-5);
  }
}

TEST_CASE("the grid finds exactly the radius network's pairs on 10000 random points") {
  std::mt19937_64 rng(11);
  for (double rho : {0.5, 1.0, 3.0}) {
    CAPTURE(rho);
    std::uniform_real_distribution<double> u(0.0, 100.0);
    std::vector<double> x(10000), y(10000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = u(rng), y[i] = u(rng);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> brute;
    for (std::uint32_t i = 0; i < x.size(); ++i)
      for (std::uint32_t j = i + 1; j < x.size(); ++j)
        if ((x[i] - x[j]) * (x[i] - x[j]) + (y[i] - y[j]) * (y[i] - y[j]) < rho * rho) brute.emplace_back(i, j);
    CHECK(pairs_within(x, y, rho) == brute);
  }
}

TEST_CASE("radius networks hear exactly the robots within rho and nobody else") {
  const World world = world_from_yaml(R"(name: radius
time: {dt: 0.01, duration: 1}
physics: euler
robots:
  - {model: single_integrator, radius: 0, position: [[0, 0], [0.9, 0], [2.5, 0], [2.5, 0.95]]}
network: {type: radius, rho: 1}
controller: {type: consensus}
)",
                                      "radius.yaml");
  const GraphAnalysis g = analyze_graph(adjacency_matrix(*world.network, initial_state(world)), false);
  CHECK(g.adjacency(0, 1) == 1.0);
  CHECK(g.adjacency(2, 3) == 1.0);
  CHECK(g.adjacency(1, 2) == 0.0);  // 1.6 m apart
  CHECK(g.components.size() == 2);
}

TEST_CASE("bad graphs are refused with the line and key") {
  const std::string base = R"(name: bad
time: {dt: 0.01, duration: 1}
physics: euler
robots:
  - {model: single_integrator, radius: 0, count: 3, position: [[0, 0], [1, 0], [0, 1]]}
controller: {type: consensus}
)";
  auto error = [&](const std::string& network) -> std::string {
    try {
      world_from_yaml(base + network, "bad.yaml");
    } catch (const WorldError& e) {
      return e.what();
    }
    return "loaded";
  };
  CHECK(error("network: {type: graph, edges: [[0, 3]]}\n")
            .find("bad.yaml:7:36: network.edges[0][1]: robot 3 does not exist") == 0);
  CHECK(error("network: {type: graph, edges: [[1, 1]]}\n").find("self-loop") != std::string::npos);
  CHECK(error("network: {type: graph, adjacency: [[0, 1], [1, 0]]}\n").find("must be a 3×3 matrix") !=
        std::string::npos);
  CHECK(error("network: {type: graph, adjacency: [[0, 1, 0], [1, 0], [0, 0, 0]]}\n")
            .find("network.adjacency[1]: must have 3 entries") != std::string::npos);
  CHECK(error("network: {type: graph, edges: [[0, 1]], weights: [-2]}\n").find("network.weights[0]: must be ≥ 0") !=
        std::string::npos);
  CHECK(error("network: {type: graph, adjacency: [[0, -1, 0], [-1, 0, 0], [0, 0, 0]]}\n").find("must be ≥ 0") !=
        std::string::npos);
  CHECK(error("network: {type: graph, adjacency: [[1, 0, 0], [0, 0, 0], [0, 0, 0]]}\n").find("self-loop") !=
        std::string::npos);
  CHECK(error("network: {type: graph, adjacency: [[0, 1, 0], [0, 0, 0], [0, 0, 0]]}\n").find("symmetric") !=
        std::string::npos);
  CHECK(error("network: {type: radius, rho: 0}\n").find("network.rho: must be > 0") != std::string::npos);
  CHECK(error("network: {type: graph, named: cycle, edges: [[0, 1]]}\n").find("exactly one of") != std::string::npos);
  CHECK(error("").find("needs a network") != std::string::npos);
  // a misspelt repulsion key is located at its own line, like every other key
  std::string with_repulsion = base;
  with_repulsion.replace(with_repulsion.find("controller: {type: consensus}"), 29,
                         "controller: {type: consensus, repulsion: {beta: 1, nn: 2}}");
  std::string repulsion_error = "loaded";
  try {
    world_from_yaml(with_repulsion + "network: {type: complete}\n", "bad.yaml");
  } catch (const WorldError& e) {
    repulsion_error = e.what();
  }
  CHECK(repulsion_error.find("bad.yaml:6:52: controller.repulsion.nn: unknown key") == 0);
}

TEST_CASE("a sweep over N shows the all-to-all rate growing as N") {
  const World base = lab_world("consensus_convergence_vs_n.yaml");
  REQUIRE(base.sweep.has_value());
  const Sweep sweep = run_sweep(world_path("consensus_convergence_vs_n.yaml"), {}, *base.sweep);
  REQUIRE(sweep.rows.size() == base.sweep->axes[0].values.size());
  CHECK(sweep.numeric);
  for (const SweepRow& row : sweep.rows) {
    CAPTURE(row.value);
    const double n = static_cast<double>(row.world.robots.size());
    CHECK(n == row.x);
    const ConsensusOutcome& c = *row.result.consensus;
    CHECK(c.graph.algebraic_connectivity == doctest::Approx(n));
    REQUIRE(c.measured_rate.has_value());
    CHECK(*c.measured_rate == doctest::Approx(c.predicted.rate_discrete).epsilon(0.05));
  }
  // the times to consensus fall as N grows
  for (std::size_t k = 1; k < sweep.rows.size(); ++k)
    CHECK(*sweep.rows[k].result.consensus->time_to_consensus < *sweep.rows[k - 1].result.consensus->time_to_consensus);
  const std::string csv = sweep_csv(sweep);
  CHECK(csv.rfind("run,robots[0].count,seed,label,folder,robots,collisions,collided,min_clearance,lambda2,", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == static_cast<long>(sweep.rows.size() + 1));
}

TEST_CASE("a step beyond the stability bound is flagged") {
  // all-to-all N = 50: λ_max = 50, so dt must stay below 2/50 = 0.04 s
  const RunResult r = simulate(lab_world("consensus_all_to_all_50.yaml", {parse_override("time.dt=0.05")}));
  CHECK_FALSE(r.consensus->predicted.stable);
  CHECK(r.consensus->predicted.dt_bound == doctest::Approx(0.04));
  CHECK(r.consensus->predicted.step_factor == doctest::Approx(1.5));
  CHECK(r.consensus->final_disagreement > r.consensus->initial_disagreement);  // it diverges, as predicted
}

// Before: "connected: all meet at the mean of the initial positions … reached within 0 m" for a
// radius network that broke into two clusters ("reached" measured the centroid, which the law keeps)
TEST_CASE("a radius network that splits is called split: its groups, their meeting points, and when") {
  const std::string split_world =
      "name: split\ntime: {dt: 0.01, duration: 20}\nphysics: euler\nrobots:\n  - model: single_integrator\n"
      "    radius: 0\n    position: [[0, 0], [0.1, 0.1], [0.2, 0], [0.3, 0.1], [0.4, 0], [1.3, 0.1], [2.2, 0], "
      "[2.3, 0.1], [2.4, 0]]\nnetwork: {type: radius, rho: 1}\ncontroller: {type: consensus}\n"
      "expect: [{consensus: {within: 15, tolerance: 0.01}}]\n";
  const World world = world_from_yaml(split_world, "split.yaml");
  const RunResult r = simulate(world);
  REQUIRE(r.consensus);
  CHECK(r.consensus->graph.spanning_tree);  // connected at t = 0
  REQUIRE(r.consensus->split);
  const NetworkSplit& split = *r.consensus->split;
  CHECK(split.groups == std::vector<std::vector<int>>{{0, 1, 2, 3, 4}, {5, 6, 7, 8}});
  CHECK(split.at > 0.0);
  CHECK(split.at < 1.0);
  for (double spread : split.spreads) CHECK(spread < 1e-9);  // each group met
  CHECK(norm(split.points[1] - split.points[0]) > 1.0);      // ... out of each other's range
  CHECK(r.consensus->point_error > 0.5);                     // the robots, not the centroid
  CHECK_FALSE(r.consensus->rate_comparable());
  const std::string verdict = consensus_verdict(*r.consensus);
  CHECK(has(verdict, "SPLIT: the network broke apart at t = "));
  CHECK(has(verdict, "robots 0–4 meet at"));
  CHECK(has(verdict, "robots 5–8 meet at"));
  CHECK(has(verdict, "Predicted for the network at t = 0"));
  CHECK_FALSE(has(verdict, "reached within"));
  const Json summary = consensus_json(*r.consensus);
  CHECK(summary["measured"]["split"]["groups"].size() == 2);
  CHECK(has(summary["measured"]["rate_not_comparable_because"].get<std::string>(), "the network split at t = "));
  const std::vector<CheckResult> checks = check_expectations(world, r);
  REQUIRE(checks.size() == 1);
  CHECK_FALSE(checks[0].passed);
  CHECK(has(checks[0].message, "the network split at t = "));

  // a radius network that holds keeps the plain verdict, its point reached by every robot
  const World held = world_from_yaml(split_world.substr(0, split_world.find("expect:")) + "", "held.yaml");
  World closer = held;
  for (std::size_t i = 5; i < closer.robots.size(); ++i) closer.robots[i].init.position.x -= 0.8;
  const RunResult c = simulate(closer);
  CHECK_FALSE(c.consensus->split);
  CHECK(c.consensus->point_error < 1e-9);
  CHECK(has(consensus_verdict(*c.consensus), "reached within"));
}

// Before: "too few samples between 1% of the initial disagreement and the arithmetic's floor" for a
// run whose disagreement never fell below 60% of its start
TEST_CASE("a rate not fitted says how far the run got") {
  const RunResult r = simulate(lab_world("consensus_graph_path.yaml", {parse_override("time.duration=0.5")}));
  REQUIRE(r.consensus);
  CHECK_FALSE(r.consensus->rate_comparable());
  const std::string why = consensus_json(*r.consensus)["measured"]["rate_not_comparable_because"].get<std::string>();
  CHECK(has(why, "the disagreement fell only to "));
  CHECK(has(why, "run longer"));
  CHECK_FALSE(has(why, "contact"));
}
