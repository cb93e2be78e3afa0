#pragma once
// What one run holds, for the files that implement Simulation: the loop (src/simulation.cpp) and
// the output layer's members (src/outputs/simulation_outputs.cpp), which reads what it records.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/analysis/analysis.hpp"
#include "swarmbox/control/safety_filter.hpp"
#include "swarmbox/controller.hpp"
#include "swarmbox/sim/serial_scope.hpp"
#include "swarmbox/sim/backend.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/sim/pairs.hpp"
#include "swarmbox/simulation.hpp"
#include "world_files/random.hpp"

namespace swarmbox {

// It lives on the heap and never moves, so the trackers' references to the world and the
// controller's pointer to the network stay valid however the Simulation moves.
struct Simulation::Impl {
  explicit Impl(World w);
  void ensure_running() const;
  // the network follows the state once per step, before anyone reads it
  void sense();
  // what the world's controller senses at this step: the state `network.delay` steps ago plus
  // `sensing` noise, drawn once per step; the true state itself when both are ideal
  const State& perceived();
  void compute_own_controls(Controls& out);
  // the controller on this world and state (the run's own, or the mapping's view), its failures named
  void compute_law(const World& law_world, const State& law_state, Controls& out);
  void compute_world_law(const World& law_world, const State& law_state, Controls& out);
  // u(k) is known: observe state k, then advance it (or end the run at the final step); `own`:
  // the world's controller computed them (its metrics are measured too)
  void advance(const Controls& controls, bool own);
  // every analysis sees state k and u(k)
  void observe_analyses(const Controls& controls, bool own);
  // one step of the world's own controller (compute, then advance)
  void step_own();
  // integrators' headings, for whoever reads them next (pending_headings.hpp)
  void settle_headings();
  // settles them when a step or a run ends, thrown out of or not: a caller may hold the state
  struct SettleOnExit {
    Impl& m;
    ~SettleOnExit() {
      try {
        m.settle_headings();
      } catch (...) {  // (only a worker's allocation could fail: the headings stay as they were)
      }
    }
  };
  // whether someone reads integrators' headings at the observation of step k
  bool headings_read_at(std::int64_t k) const;

  World world;
  State state;
  Controls u;  // scratch for the world's controller
  State initial;
  Controls last_controls;
  std::unique_ptr<Backend> backend;
  std::optional<Network> network;
  std::unique_ptr<Controller> controller;
  // controller.mapping: the law sees this world (single integrators) and this state (the points l
  // ahead of the axles), and computes these controls
  std::optional<World> law_world;
  State law_state;
  Controls law_u;
  struct GroupLaw {
    std::vector<std::size_t> robots;  // the group's, in the world's order
    std::unique_ptr<World> world;     // the world with this law as its controller (laws keep references)
    std::unique_ptr<Controller> controller;
    Controls u;
  };
  std::vector<GroupLaw> group_laws;  // robots[g].controller
  std::optional<SafetyFilter> safety;  // `safety:`, between any controls and the robots
  Controls filtered;
  std::int64_t filtered_at = -1;  // the step whose own controls the safety filter has already seen
  // integrators' headings noted by the backend and the commanded velocities, settled only where
  // read: by a law other than the built-in ones, an observer or analysis that asks, the caller
  PendingHeadings pending;
  SplitChooser split;  // whether a step goes to the workers (timed at the run's first steps)
  bool headings_noted = false;       // something may be pending since the last settle
  bool law_reads_headings = false;   // a user's law, group laws, a mapping or a safety filter
  bool footprints_read_headings = false;  // robots' collision circles ahead of their axles
  bool velocity_commanded = false;  // some robot's velocity is its control (apply_commanded_velocity)
  CollisionMonitor collisions;
  AnalysisPlan plan;  // before the trackers, which keep references to its specs
  std::vector<std::unique_ptr<Analysis>> analyses;  // built-in and registered, through analysis.hpp's door
  std::vector<StepObserver*> observers;
  std::unique_ptr<StepObserver> recorder;  // what write_outputs() needs (outputs/outputs.hpp)
  NeighborSearch search;  // for neighbors(ρ)
  PairSearch pair_search;  // for pairs(ρ)
  Neighbors found;
  std::string custom_type, running_note;  // a registered controller's name, and what a crash says
  std::int64_t sensed_step = -1;
  std::deque<State> past;  // network.delay: the states the controller will hear
  State sensed;
  std::int64_t perceived_step = -1;
  std::optional<Random> sensing_noise;
  bool observed_any = false, finished = false;
  std::optional<std::string> failure;
};

}  // namespace swarmbox
