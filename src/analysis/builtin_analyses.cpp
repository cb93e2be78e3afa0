// The built-in analyses behind the one door of analysis.hpp: navigation, consensus and flocking
// (the trackers of their own files, with the plan's parameters) and the user's metrics.
#include <algorithm>

#include <nlohmann/json.hpp>
#include <cmath>

#include "swarmbox/analysis/analysis.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/simulation.hpp"

namespace swarmbox {
namespace {

class NavigationAnalysis final : public Analysis {
 public:
  NavigationAnalysis(const World& world, const PotentialFieldSpec& spec) : spec_(spec), tracker_(world, spec) {}
  void observe(const Observation& now) override { tracker_.observe(now.state); }
  void conclude(const State& final_state, RunResult& r) const override {
    r.navigation = tracker_.finish(final_state);
    r.navigation_spec = spec_;
  }
  bool reads_headings(std::int64_t) const override { return false; }

 private:
  const PotentialFieldSpec& spec_;
  NavigationTracker tracker_;
};

class ArrivalAnalysis final : public Analysis {
 public:
  explicit ArrivalAnalysis(const ArrivalSpec& spec) : tracker_(spec) {}
  void observe(const Observation& now) override { tracker_.observe(now.state); }
  void conclude(const State& final_state, RunResult& r) const override { r.arrival = tracker_.finish(final_state); }

 private:
  ArrivalTracker tracker_;
};

// How far the network's listed pairs are from their distances: max |‖p_j − p_i‖ − d_ij|, when it
// first fell below the tolerance, and at the end (summary.json's analyses.formation).
class FormationAnalysis final : public Analysis {
 public:
  FormationAnalysis(const World& world, const FormationSpec& spec) : spec_(spec), points_(world) {}
  void observe(const Observation& now) override {
    error_ = worst_error(now);
    if (!initial_) initial_ = error_;
    if (!formed_at_ && error_ <= spec_.tolerance) formed_at_ = now.state.time;
  }
  void conclude(const State&, RunResult& r) const override {
    FormationOutcome& o = r.formation.emplace();
    o.tolerance = spec_.tolerance;
    o.initial_error = initial_.value_or(0.0);
    o.final_error = error_;
    o.time_formed = formed_at_;
    o.measured_ahead = points_.ahead();
    r.analyses.emplace_back("formation", Json{{"tolerance", o.tolerance},
                                              {"initial_error", o.initial_error},
                                              {"final_error", o.final_error},
                                              {"formed", o.formed()},
                                              {"time_formed", o.time_formed ? Json(*o.time_formed) : Json(nullptr)},
                                              {"measured_ahead", o.measured_ahead}});
  }
  bool reads_headings(std::int64_t) const override { return points_.ahead() > 0.0; }

 private:
  double worst_error(const Observation& now) {
    const State& s = points_.of(now.state);  // the points the law drives
    const std::size_t n = s.size();
    double worst = 0.0;
    const auto pair = [&](std::size_t i, std::size_t j) {
      worst = std::max(worst, std::abs(norm(s.position(j) - s.position(i)) - spec_.distances[i * n + j]));
    };
    if (!now.network || now.network->complete()) {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
          if (i != j) pair(i, j);
      return worst;
    }
    const Neighbors& nb = now.network->neighbors();
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t e = nb.begin[i]; e < nb.begin[i + 1]; ++e) pair(i, nb.index[e]);
    return worst;
  }
  const FormationSpec& spec_;
  LawPoints points_;
  double error_ = 0.0;
  std::optional<double> initial_, formed_at_;
};

class ConsensusAnalysis final : public Analysis {
 public:
  ConsensusAnalysis(const World& world, const ConsensusSpec& spec) : tracker_(world, spec) {}
  void observe(const Observation& now) override {
    tracker_.observe(now.state, now.collisions.step_robot_clearance(), now.network);
  }
  void conclude(const State& final_state, RunResult& r) const override { r.consensus = tracker_.finish(final_state); }
  bool reads_headings(std::int64_t) const override { return tracker_.reads_headings(); }

 private:
  ConsensusTracker tracker_;
};

class FlockingAnalysis final : public Analysis {
 public:
  FlockingAnalysis(const World& world, const FlockingSpec& spec) : tracker_(world, spec) {}
  void observe(const Observation& now) override {
    tracker_.observe(now.state, *now.network, now.collisions.step_robot_clearance(),
                     now.collisions.report().robot_obstacle);
  }
  void conclude(const State& final_state, RunResult& r) const override { r.flocking = tracker_.finish(final_state); }
  bool reads_headings(std::int64_t) const override { return false; }

 private:
  FlockingTracker tracker_;
};

// the world's metrics and the law's own, sampled when the other analyses' series are
class MetricsAnalysis final : public Analysis {
 public:
  MetricsAnalysis(const World& world, const AnalysisPlan& plan)
      : tracker_(world, plan.consensus ? ConsensusTracker::stride_for(world.time.steps)
                                       : FlockingTracker::stride_for(world.time.steps)),
        user_metrics_(!world.metrics.empty()) {}
  void observe(const Observation& now) override { tracker_.observe(now.state, now.law); }
  void conclude(const State&, RunResult& r) const override { r.metrics = tracker_.finish(); }
  // the world's metrics are the user's functions; a law's own metrics come from a law the engine
  // already settles the headings for (a user's: Simulation::Impl::law_reads_headings)
  bool reads_headings(std::int64_t) const override { return user_metrics_; }

 private:
  MetricsTracker tracker_;
  bool user_metrics_;
};

}  // namespace

std::unique_ptr<Analysis> make_expectations_analysis(const World& world);  // expectations.cpp

AnalysisFactory find_analysis(const std::string& name) {
  if (name == "navigation")
    return [](const World& w, const AnalysisPlan& p) -> std::unique_ptr<Analysis> {
      return std::make_unique<NavigationAnalysis>(w, *p.navigation);
    };
  if (name == "arrival")
    return [](const World&, const AnalysisPlan& p) -> std::unique_ptr<Analysis> {
      return std::make_unique<ArrivalAnalysis>(*p.arrival);
    };
  if (name == "formation")
    return [](const World& w, const AnalysisPlan& p) -> std::unique_ptr<Analysis> {
      return std::make_unique<FormationAnalysis>(w, *p.formation);
    };
  if (name == "consensus")
    return [](const World& w, const AnalysisPlan& p) -> std::unique_ptr<Analysis> {
      return std::make_unique<ConsensusAnalysis>(w, *p.consensus);
    };
  if (name == "flocking")
    return [](const World& w, const AnalysisPlan& p) -> std::unique_ptr<Analysis> {
      return std::make_unique<FlockingAnalysis>(w, *p.flocking);
    };
  if (name == "metrics")
    return [](const World& w, const AnalysisPlan& p) -> std::unique_ptr<Analysis> {
      return std::make_unique<MetricsAnalysis>(w, p);
    };
  if (name == "expectations")
    return [](const World& w, const AnalysisPlan&) { return make_expectations_analysis(w); };
  return find_registered_analysis(name);
}

}  // namespace swarmbox
