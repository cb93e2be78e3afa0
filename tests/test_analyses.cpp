// Analyses follow the question, not the law: a user's law gets the analysis its robots and network
// imply (or the world's `analysis:`), predictions that belong to another law are labelled "for
// comparison", and the user's own metrics reach metrics.csv, summary.json and a sweep.
#include <doctest/doctest.h>

#include <cmath>

#include "support.hpp"
#include "swarmbox/outputs/metrics_csv.hpp"
#include "swarmbox/outputs/summary_json.hpp"
#include "swarmbox/outputs/trajectory_csv.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/study/study.hpp"
#include "swarmbox/all.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

// the lab's sum form, u_i = k Σ_j a_ij (p_j − p_i), written as a user's law
struct SumConsensus : Controller {
  explicit SumConsensus(const ControllerParams& p) : gain(p.number("gain", 1.0)) {}
  void compute(const World& w, const State& s, Controls& u) override {
    const std::size_t n = s.size();
    const std::vector<double>& a = w.network->adjacency;  // empty: complete, a_ij = 1
    for (std::size_t i = 0; i < n; ++i) {
      Vec2 sum;
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) sum += (a.empty() ? 1.0 : a[i * n + j]) * (s.position(j) - s.position(i));
      u.set(i, gain * sum);
    }
  }
  // its own quantity: the robots' mean distance from the origin
  MetricValues metrics(const World&, const State& s) override {
    double sum = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) sum += norm(s.position(i));
    return {{"mean_radius", sum / static_cast<double>(s.size())}};
  }
  double gain;
};

double spread(const World&, const State& s) {
  double worst = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = 0; j < s.size(); ++j) worst = std::max(worst, norm(s.position(i) - s.position(j)));
  return worst;
}

// an analysis of the user's own: when every robot first came within 0.5 m of the centroid
struct Arrival : Analysis {
  void observe(const Observation& now) override {
    ++seen;
    if (time) return;
    Vec2 c;
    for (std::size_t i = 0; i < now.state.size(); ++i) c += now.state.position(i);
    c = (1.0 / static_cast<double>(now.state.size())) * c;
    double worst = 0.0;
    for (std::size_t i = 0; i < now.state.size(); ++i) worst = std::max(worst, norm(now.state.position(i) - c));
    if (worst < 0.5) time = now.state.time;
  }
  void conclude(const State&, RunResult& r) const override {
    r.analyses.emplace_back("test_arrival", Json{{"time", time ? Json(*time) : Json(nullptr)}, {"steps_seen", seen}});
  }
  std::optional<double> time;
  std::int64_t seen = 0;
};

// a law that names its own quantity after one of metrics.csv's columns
struct ClaimsDisagreement : SumConsensus {
  using SumConsensus::SumConsensus;
  MetricValues metrics(const World&, const State&) override { return {{"disagreement", 0.0}}; }
};

struct Registered {
  Registered() {
    register_controller<ClaimsDisagreement>("test_claims_disagreement");
    register_analysis("test_arrival", [](const World&, const AnalysisPlan&) { return std::make_unique<Arrival>(); });
    register_controller<SumConsensus>("test_sum_consensus");
    register_metric("test_spread", spread);
    register_metric("test_nan_after_1s", [](const World&, const State& s) { return s.time > 1.0 ? NAN : 0.0; });
  }
};
const Registered registered;

const std::vector<Override> kEuler = {{"physics", "euler"}, {"time.duration", "20"}};

}  // namespace

TEST_CASE("a user's consensus law gets the consensus analysis of the built-in law, its prediction for comparison") {
  const World builtin = lab_world("consensus_graph_path.yaml", kEuler);
  std::vector<Override> mine_sets = kEuler;
  mine_sets.push_back({"controller", "{type: test_sum_consensus, gain: 1}"});
  const World mine = lab_world("consensus_graph_path.yaml", mine_sets);
  const RunResult a = simulate(builtin), b = simulate(mine);
  REQUIRE(a.consensus);
  REQUIRE(b.consensus);  // implied: single integrators with a network
  REQUIRE(a.consensus->times.size() == b.consensus->times.size());
  for (std::size_t k = 0; k < a.consensus->times.size(); ++k)
    CHECK(std::abs(a.consensus->disagreement[k] - b.consensus->disagreement[k]) < 1e-12);
  REQUIRE(a.consensus->measured_rate);
  REQUIRE(b.consensus->measured_rate);
  CHECK(std::abs(*a.consensus->measured_rate - *b.consensus->measured_rate) < 1e-12);
  CHECK(a.consensus->prediction_of.empty());
  CHECK(b.consensus->prediction_of == "the Laplacian protocol u = −k L p (k = 1)");
  const Json s = summary_json(mine, b);
  CHECK(s["controller"] == "test_sum_consensus");
  CHECK(s["consensus"]["predicted"]["for_comparison"].get<std::string>().find("for comparison") != std::string::npos);
  CHECK_FALSE(summary_json(builtin, a)["consensus"]["predicted"].contains("for_comparison"));
  CHECK(consensus_verdict(*b.consensus).find("for comparison") != std::string::npos);
  // metrics.csv: the same disagreement column, then the law's own metric
  const std::string csv = metrics_csv(b);
  CHECK(csv.substr(0, csv.find('\n')) == "t,disagreement,mean_radius");
  CHECK(metrics_csv(a).substr(0, metrics_csv(a).find('\n')) == "t,disagreement");
}

// Before (issue 50): a law's metrics() could report `t` or `disagreement`: metrics.csv's header
// read t,disagreement,radius,t.
TEST_CASE("a law's own metric may not take a name metrics.csv gives its own column") {
  std::vector<Override> sets = kEuler;
  sets.push_back({"controller", "{type: test_claims_disagreement}"});
  const World w = lab_world("consensus_graph_path.yaml", sets);
  CHECK_THROWS_WITH_AS(simulate(w), doctest::Contains("a name metrics.csv gives its own column"), std::runtime_error);
  CHECK_THROWS_AS(register_metric("t", spread), std::invalid_argument);
}

TEST_CASE("analysis: in a world chooses the analyses whatever the law, none switches them off") {
  std::vector<Override> sets = kEuler;
  sets.push_back({"controller", "{type: test_sum_consensus}"});
  sets.push_back({"analysis", "[{consensus: {gain: 2, tolerance: 0.01}}, {navigation: {goal: [1, 2]}}]"});
  const World w = lab_world("consensus_graph_path.yaml", sets);
  Simulation sim(w);
  REQUIRE(sim.analyses().consensus);
  CHECK(sim.analyses().consensus->gain == 2.0);
  CHECK(sim.analyses().consensus_prediction_of == "the Laplacian protocol u = −k L p (k = 2)");
  REQUIRE(sim.analyses().navigation);
  CHECK(sim.analyses().navigation->goal.x == 1.0);
  sim.run();
  const RunResult r = sim.result();
  REQUIRE(r.navigation);
  CHECK(r.consensus->tolerance == 0.01);
  const Json s = summary_json(w, r);
  CHECK(s["goal"]["position"] == Json::array({1.0, 2.0}));
  CHECK(s.contains("consensus"));

  sets.back() = {"analysis", "none"};
  const RunResult none = simulate(lab_world("consensus_graph_path.yaml", sets));
  CHECK_FALSE(none.consensus);
  CHECK_FALSE(none.navigation);
  // the world's own built-in law with analysis: its own prediction stays its own
  const World own = lab_world("consensus_graph_path.yaml", {{"analysis", "[consensus]"}});
  CHECK(Simulation(own).analyses().consensus_prediction_of.empty());
}

TEST_CASE("a flock driven by the caller's controls gets the flocking analysis, claiming no alignment it did not see") {
  const World w = lab_world("flocking_radius.yaml", {{"time.duration", "2"}, {"physics", "euler"}});
  Simulation sim(w);
  sim.drive_with("python: zeros");
  while (!sim.done()) sim.step(Controls(sim.size()));
  const RunResult r = sim.result();
  REQUIRE(r.flocking);
  CHECK_FALSE(r.flocking->time_aligned);
  CHECK(r.flocking->prediction_of == "the world's flocking law");
  const Json s = summary_json(sim.world(), r);
  CHECK(s["flocking"]["predictions_for_comparison"].get<std::string>().find("by the world's flocking law, for comparison") !=
        std::string::npos);
}

TEST_CASE("analysis: and metrics: are checked where they are written") {
  const std::string base =
      "name: a\ntime: {dt: 0.1, duration: 1}\nrobots:\n  - {model: single_integrator, position: [[0, 0], [1, 0]]}\n";
  CHECK(world_error_of(base + "analysis: [consensus]\n").problem().find("needs a network") != std::string::npos);
  CHECK(world_error_of(base + "analysis: [navigation]\n").problem().find("needs a goal") != std::string::npos);
  const WorldError typo = world_error_of(base + "network: {type: complete}\nanalysis: [consensos]\n");
  CHECK(typo.key_path() == "analysis[0]");
  CHECK(typo.line() == 6);
  CHECK(typo.problem().find("did you mean 'consensus'") != std::string::npos);
  CHECK(world_error_of(base + "network: {type: complete}\nanalysis: [consensus, consensus]\n").problem().find(
            "listed twice") != std::string::npos);
  CHECK(world_error_of(base + "analysis: [{navigation: {goal: [1, 1], tol: 1}}]\n").key_path() ==
        "analysis[0].navigation.tol");
  const WorldError unknown = world_error_of(base + "metrics: [test_sprad]\n");
  CHECK(unknown.key_path() == "metrics[0]");
  CHECK(unknown.line() == 5);
  CHECK(unknown.problem().find("did you mean 'test_spread'") != std::string::npos);
  CHECK_THROWS_AS(register_metric("disagreement", spread), std::invalid_argument);
  CHECK_THROWS_AS(register_metric("test_spread", spread), std::invalid_argument);
}

TEST_CASE("a registered metric is measured at every step and summarised over the run") {
  const World w = lab_world("consensus_graph_path.yaml", {{"physics", "euler"}, {"time.duration", "5"},
                                                          {"metrics", "[test_spread]"}});
  StateLog log;
  const RunResult r = run_logged(w, log);
  REQUIRE(r.metrics.size() == 1);
  const MetricSeries& m = r.metrics[0];
  CHECK(m.name == "test_spread");
  CHECK(m.source == "world");
  CHECK(m.steps == static_cast<std::int64_t>(log.states.size()));
  double lo = INFINITY, hi = -INFINITY, sum = 0.0, t_lo = 0.0;
  for (const State& s : log.states) {
    const double v = spread(w, s);
    if (v < lo) lo = v, t_lo = s.time;
    hi = std::max(hi, v);
    sum += v;
  }
  CHECK(m.min == lo);
  CHECK(m.max == hi);
  CHECK(m.time_of_min == t_lo);
  CHECK(m.time_of_max == 0.0);  // the robots only come together
  CHECK(m.mean == doctest::Approx(sum / static_cast<double>(log.states.size())).epsilon(1e-12));
  CHECK(m.final == spread(w, log.states.back()));
  const Json s = summary_json(w, r);
  CHECK(s["metrics"]["test_spread"]["final"] == m.final);
  CHECK(s["metrics"]["test_spread"]["time_of_min"] == t_lo);
  const std::string csv = metrics_csv(r);
  CHECK(csv.substr(0, csv.find('\n')) == "t,disagreement,test_spread");
}

TEST_CASE("a metric that is not a number stops the run, naming the metric and the step") {
  const World w = lab_world("consensus_graph_path.yaml", {{"metrics", "[test_nan_after_1s]"}});
  Simulation sim(w);
  try {
    sim.run();
    FAIL("the run went on");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("metric 'test_nan_after_1s' at step 101 (t = 1.01 s) is nan") !=
          std::string::npos);
  }
  CHECK_THROWS_AS(sim.step(), std::logic_error);  // the run is over
}

TEST_CASE("a sweep carries the world's metrics as outcome columns") {
  const ScratchFolder dir("analyses-sweep");
  const std::string file = dir / "w.yaml";
  std::ofstream(file) << "name: s\ntime: {dt: 0.05, duration: 2}\nphysics: euler\nrobots:\n"
                         "  - {model: single_integrator, radius: 0, position: [[0, 0], [4, 1], [3, 5]]}\n"
                         "network: {type: complete}\ncontroller: {type: test_sum_consensus, gain: 1}\n"
                         "metrics: [test_spread]\n";
  const Study study(file, {}, StudySpec{{SweepSpec{"controller.gain", {"0.5", "1"}, {}}}, {}});
  CHECK(study.kind() == StudyKind::consensus);  // implied by the robots and the network
  CHECK(study.csv_header().find(",test_spread_final,test_spread_mean,test_spread_min,test_spread_max") !=
        std::string::npos);
  const StudyRow row = run_study_run(study, 1);
  REQUIRE(row.error.empty());
  const RunResult direct = simulate(study.world(1));
  std::string final_cell;
  append_number(final_cell, direct.metrics[0].final);
  const auto& metrics = study.metrics();
  for (std::size_t k = 0; k < metrics.size(); ++k)
    if (metrics[k].name == "test_spread_final") CHECK(row.metrics[k] == final_cell);
}

TEST_CASE("a registered analysis observes every step beside the built-in ones and concludes in summary.json") {
  const World w = lab_world("consensus_graph_path.yaml",
                            {{"physics", "euler"}, {"analysis", "[{consensus: {tolerance: 0.5}}, test_arrival]"}});
  Simulation sim(w);
  CHECK(sim.analyses().registered == std::vector<std::string>{"test_arrival"});
  sim.run();
  const RunResult r = sim.result();
  REQUIRE(r.analyses.size() == 1);
  const Json s = summary_json(w, r);
  REQUIRE(r.consensus->time_to_consensus);
  CHECK(s["analyses"]["test_arrival"]["time"] == *r.consensus->time_to_consensus);  // the same question, asked twice
  CHECK(s["analyses"]["test_arrival"]["steps_seen"] == w.time.steps + 1);
  // alone, it is the only analysis
  const RunResult alone = simulate(lab_world("consensus_graph_path.yaml", {{"analysis", "[test_arrival]"}}));
  CHECK_FALSE(alone.consensus);
  CHECK(alone.analyses.size() == 1);
  const std::string base =
      "name: a\ntime: {dt: 0.1, duration: 1}\nrobots:\n  - {model: single_integrator, position: [[0, 0], [1, 0]]}\n";
  CHECK(world_error_of(base + "analysis: [test_arival]\n").problem().find("did you mean 'test_arrival'") !=
        std::string::npos);
  CHECK(world_error_of(base + "analysis: [{test_arrival: {k: 1}}]\n").problem().find("takes no keys") !=
        std::string::npos);
  CHECK_THROWS_AS(register_analysis("test_arrival", [](const World&, const AnalysisPlan&) {
                    return std::make_unique<Arrival>();
                  }),
                  std::invalid_argument);
  CHECK_THROWS_AS(register_analysis("consensus", [](const World&, const AnalysisPlan&) {
                    return std::make_unique<Arrival>();
                  }),
                  std::invalid_argument);
}
