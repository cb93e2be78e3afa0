#pragma once
// The loop, as an object. Each step: sense (the network), control u(k) (the world's controller or
// the caller's), observe (collisions, metrics, recorders), then the backend advances k → k+1.
// `swarmbox run`, the Python module and user code all drive this one loop.
//
//   swarmbox::Simulation sim(swarmbox::load_world("worlds/consensus_graph_path.yaml"));
//   while (!sim.done()) sim.step();               // or sim.step(my_controls)
//   std::cout << sim.summary().dump(2);
//
// This header is kept light (a consumer's file parses it in about a second): what a run concludes
// is swarmbox/run_result.hpp, summary() needs <nlohmann/json.hpp>; swarmbox/swarmbox.hpp has both.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmbox/cancel.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

using Json = nlohmann::ordered_json;  // keys keep their order, so output is stable

struct AnalysisPlan;
struct CollisionReport;
struct Neighbors;
struct NeighborPairs;
struct RunResult;  // swarmbox/run_result.hpp

/// Sees every state of a run, once its controls u(k) are known.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void observe(const State& state, const Controls& u) = 0;
  /// Whether observe() reads integrators' headings at this step: the engine works them out only
  /// for steps where someone does (pending_headings.hpp). By default, every step.
  virtual bool reads_headings(std::int64_t step) const {
    (void)step;
    return true;
  }
};

struct RunOptions {
  std::vector<StepObserver*> observers;
  std::function<void(std::int64_t step)> on_step;  ///< progress reporting, called after every step
  const std::atomic<bool>* cancel = nullptr;       ///< checked before every step
};

/// A NaN or infinity appeared: the run cannot go on.
class NumericalBlowUp : public std::runtime_error {
 public:
  NumericalBlowUp(std::int64_t step, double time, std::size_t robot, const std::string& what);
  std::int64_t step;
  std::size_t robot;
};

struct OutputsWritten;
class OutputTransaction;

class Simulation {
 public:
  /// A run of the world from its initial state. Nothing is recorded for write_outputs(): pass
  /// OutputOptions (what swarmbox run writes by default: OutputOptions{}) to record it.
  explicit Simulation(World world);
  Simulation(World world, const OutputOptions& outputs);
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  ~Simulation();

  const World& world() const;
  const State& state() const;
  std::size_t size() const { return state().size(); }
  /// The run's last step index K = duration / dt: states 0..K, K + 1 calls to step().
  std::int64_t steps() const;
  /// True once the final state (step K) has been observed: step() K + 1 times.
  bool done() const;

  /// One step under the world's controller: u(k) from the state, observed, then k → k+1. At the
  /// final step it observes the final state (with u evaluated there) and ends the run without
  /// advancing. Throws std::logic_error when the world names no controller or the run is over,
  /// NumericalBlowUp on a NaN or infinity (naming the step and robot; the run is then over).
  void step();
  /// The same with the caller's controls: u.ux, u.uy of size N (velocities for single
  /// integrators, accelerations for double integrators, (u₁, u₂) for unicycles).
  void step(const Controls& u);
  /// Names what computes the controls given to step(u), for every output (World::driven_by), e.g.
  /// "python: my_law"; without it a step(u) loop is "caller's controls".
  void drive_with(std::string label);
  /// step() until done(), with the options' observers, progress and cancellation.
  void run(const RunOptions& options = {});

  /// The world's controller at the current state, without stepping.
  Controls controls();

  /// Every robot's neighbours strictly within ρ at the current state, as sorted CSR rows, through
  /// the O(N) grid (the buffers are reused by the next call).
  const Neighbors& neighbors(double rho);
  /// Every pair of robots closer than ρ at the current state, each pair once (i < j), into `out`
  /// (sim/pairs.hpp; its buffers are reused when `out` is), with the distances when asked for.
  void pairs(double rho, NeighborPairs& out, bool distances = false);

  /// Sees every state from now on (not owned; must outlive the run).
  void add_observer(StepObserver& observer);

  /// Starts recording what write_outputs() needs; only before the first step.
  void record_outputs(const OutputOptions& outputs);
  /// What is being recorded for write_outputs(), if anything.
  std::optional<OutputOptions> recorded_outputs() const;

  /// The analyses that follow this run, and with what parameters (analysis_plan.hpp).
  const AnalysisPlan& analyses() const;

  /// Collisions so far.
  const CollisionReport& collisions() const;
  /// Everything the run concludes so far: at the end, what swarmbox run reports.
  RunResult result() const;
  /// summary.json of the run so far.
  Json summary() const;

  /// Writes what `swarmbox run` writes (trajectory.csv, summary.json, figures, frames, video) into
  /// `folder` as one transaction (outputs/output_folder.hpp): the folder ends up holding this run whole,
  /// or, on any failure, whatever it held before. With the options recorded, or fewer of them (a
  /// different CSV stride or frames not recorded are std::invalid_argument). Throws
  /// std::logic_error when nothing was recorded, OutputFolderBusy when another run is writing there.
  OutputsWritten write_outputs(const std::filesystem::path& folder) const;
  OutputsWritten write_outputs(const std::filesystem::path& folder, const OutputOptions& options) const;
  /// The same into a transaction the caller opened (and holds, e.g. from before the run), which is
  /// committed here; `cancel` stops the writing with RunCancelled, leaving the target as it was.
  OutputsWritten write_outputs(OutputTransaction& into, const OutputOptions& options, CancelFlag cancel = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A whole run in one call: Simulation(world).run(options).result().
RunResult simulate(const World& world, const RunOptions& options = {});

}  // namespace swarmbox
