#pragma once
// Analyses: observers of the loop that conclude something about a run. The built-in ones
// (navigation, consensus, flocking, the user's metrics) and the user's own go through one door:
// registered by name, chosen by the world's `analysis:` (analysis_plan.hpp), built for each
// Simulation, shown every state once its controls are known.
//
//   struct Arrival : swarmbox::Analysis {               // when did the centroid reach the origin?
//     void observe(const swarmbox::Observation& now) override { ... }
//     void conclude(const swarmbox::State&, swarmbox::RunResult& r) const override {
//       r.analyses.emplace_back("arrival", swarmbox::Json{{"time", time}});   // summary.json's analyses.arrival
//     }
//   };
//   swarmbox::register_analysis("arrival", [](const World&, const AnalysisPlan&) { return std::make_unique<Arrival>(); });
//   // a world: analysis: [consensus, arrival]
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swarmbox/analysis/analysis_plan.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

class CollisionMonitor;
class Controller;
class Network;
struct RunResult;

/// What an analysis sees of step k.
struct Observation {
  const World& world;
  const State& state;                  ///< state k
  const Controls& controls;            ///< u(k)
  const Network* network;              ///< the world's network, sensed at step k; nullptr: none
  const CollisionMonitor& collisions;  ///< having observed state k
  Controller* law;                     ///< the world's controller when it computed u(k); nullptr otherwise
};

class Analysis {
 public:
  virtual ~Analysis() = default;
  virtual void observe(const Observation& now) = 0;
  /// What the run concludes so far, written into the result: the built-ins fill their fields, a
  /// user's analysis adds its block to RunResult::analyses.
  virtual void conclude(const State& final_state, RunResult& result) const = 0;
  /// Whether observe() reads integrators' headings at this step (as StepObserver::reads_headings).
  virtual bool reads_headings(std::int64_t step) const {
    (void)step;
    return true;
  }
};

/// Builds an analysis for one run of a world (the plan says with what parameters).
using AnalysisFactory = std::function<std::unique_ptr<Analysis>(const World& world, const AnalysisPlan& plan)>;

/// Makes `name` an analysis a world may list (`analysis: [name]`). Refused as register_controller
/// refuses: twice, not an identifier, an empty factory, the built-in names (consensus, flocking,
/// navigation, metrics, none). Thread-safe; inside a PluginLoad the error is collected.
void register_analysis(const std::string& name, AnalysisFactory factory);
bool unregister_analysis(const std::string& name);
/// The analyses registered by users, sorted.
std::vector<std::string> registered_analyses();
/// The factory registered under `name` (a user's), or an empty function.
AnalysisFactory find_registered_analysis(const std::string& name);
/// The factory of a registered analysis, or of a built-in one (consensus, flocking, navigation,
/// metrics); empty when none.
AnalysisFactory find_analysis(const std::string& name);

}  // namespace swarmbox
