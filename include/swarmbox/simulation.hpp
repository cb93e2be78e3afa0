#pragma once
// The loop: for k = 0..K — control u(k) from the state, observe (collisions, metrics, recorders),
// then let the backend advance the state to k+1.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmbox/sim/collision.hpp"
#include "swarmbox/analysis/consensus_metrics.hpp"
#include "swarmbox/analysis/flocking_metrics.hpp"
#include "swarmbox/analysis/navigation_metrics.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Sees every state of a run, once its controls u(k) are known.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void observe(const State& state, const Controls& u) = 0;
};

struct RunOptions {
  std::vector<StepObserver*> observers;
  std::function<void(std::int64_t step)> on_step;  ///< progress reporting, called every step
  const std::atomic<bool>* cancel = nullptr;       ///< checked every step
};

struct RunResult {
  State initial, final;
  Controls final_controls;  ///< u evaluated at the final state
  CollisionReport collisions;
  std::optional<Box2DCrossCheck> box2d;  ///< Box2D's own contact events, beside geometry's
  std::optional<NavigationOutcome> navigation;
  std::optional<ConsensusOutcome> consensus;
  std::optional<FlockingOutcome> flocking;
  std::vector<std::string> warnings;
};

/// A NaN or infinity appeared: the run cannot go on.
class NumericalBlowUp : public std::runtime_error {
 public:
  NumericalBlowUp(std::int64_t step, double time, std::size_t robot, const std::string& what);
  std::int64_t step;
  std::size_t robot;
};

/// The run was cancelled through RunOptions::cancel.
class RunCancelled : public std::runtime_error {
 public:
  RunCancelled() : std::runtime_error("run cancelled") {}
};

RunResult simulate(const World& world, const RunOptions& options = {});

}  // namespace swarmbox
