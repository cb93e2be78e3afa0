// The built-in analyses behind the one door of analysis.hpp: navigation, consensus and flocking
// (the trackers of their own files, with the plan's parameters) and the user's metrics.
#include <algorithm>

#include "swarmbox/analysis/analysis.hpp"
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

class ConsensusAnalysis final : public Analysis {
 public:
  ConsensusAnalysis(const World& world, const ConsensusSpec& spec) : tracker_(world, spec) {}
  void observe(const Observation& now) override {
    tracker_.observe(now.state, now.collisions.step_robot_clearance());
  }
  void conclude(const State& final_state, RunResult& r) const override { r.consensus = tracker_.finish(final_state); }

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

 private:
  FlockingTracker tracker_;
};

// the world's metrics and the law's own, sampled when the other analyses' series are
class MetricsAnalysis final : public Analysis {
 public:
  MetricsAnalysis(const World& world, const AnalysisPlan& plan)
      : tracker_(world, plan.consensus ? ConsensusTracker::stride_for(world.time.steps)
                                       : FlockingTracker::stride_for(world.time.steps)) {}
  void observe(const Observation& now) override { tracker_.observe(now.state, now.law); }
  void conclude(const State&, RunResult& r) const override { r.metrics = tracker_.finish(); }

 private:
  MetricsTracker tracker_;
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
