#include "swarmbox/simulation.hpp"

#include <cmath>
#include <sstream>

#include "swarmbox/sim/backend.hpp"
#include "swarmbox/control/builtin.hpp"
#include "swarmbox/sim/dynamics.hpp"
#include "swarmbox/sim/network.hpp"

namespace swarmbox {
namespace {

std::string blow_up_message(std::int64_t step, double time, std::size_t robot, const std::string& what) {
  std::ostringstream msg;
  msg << "numerical blow-up at step " << step << " (t = " << time << " s): robot " << robot << " has " << what;
  return msg.str();
}

void check_controls(const State& s, const Controls& u) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::isfinite(u.ux[i]) && std::isfinite(u.uy[i])) continue;
    std::ostringstream what;
    what << "a non-finite control u = (" << u.ux[i] << ", " << u.uy[i] << ") at position (" << s.x[i] << ", " << s.y[i]
         << ")";
    throw NumericalBlowUp(s.step, s.time, i, what.str());
  }
}

void check_state(const State& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && std::isfinite(s.vx[i]) && std::isfinite(s.vy[i])) continue;
    std::ostringstream what;
    what << "a non-finite state p = (" << s.x[i] << ", " << s.y[i] << "), v = (" << s.vx[i] << ", " << s.vy[i] << ")";
    throw NumericalBlowUp(s.step, s.time, i, what.str());
  }
}

}  // namespace

NumericalBlowUp::NumericalBlowUp(std::int64_t step_, double time, std::size_t robot_, const std::string& what)
    : std::runtime_error(blow_up_message(step_, time, robot_, what)), step(step_), robot(robot_) {}

RunResult simulate(const World& world, const RunOptions& options) {
  RunResult result;
  State state = initial_state(world);
  Controls u;
  u.ux.assign(state.size(), 0.0);
  u.uy.assign(state.size(), 0.0);

  std::unique_ptr<Backend> backend = make_backend(world, state);
  CollisionMonitor collisions(world);
  std::optional<NavigationTracker> navigation;
  if (const auto* spec = std::get_if<PotentialFieldSpec>(&world.controller)) navigation.emplace(world, *spec);
  std::optional<ConsensusTracker> consensus;
  if (const auto* spec = std::get_if<ConsensusSpec>(&world.controller)) consensus.emplace(world, *spec);
  std::optional<FlockingTracker> flocking;
  if (const auto* spec = std::get_if<FlockingSpec>(&world.controller)) flocking.emplace(world, *spec);
  std::optional<Network> network;
  if (world.network) network.emplace(*world.network, state.size());

  const std::int64_t steps = world.time.steps;
  for (std::int64_t k = 0;; ++k) {
    state.step = k;
    state.time = static_cast<double>(k) * world.time.dt;

    // sense and control
    if (network) network->update(state);
    compute_controls(world, state, network ? &*network : nullptr, u);
    check_controls(state, u);
    for (std::size_t i = 0; i < state.size(); ++i) apply_commanded_velocity(world.robots[i].model, i, u, state);
    if (k == 0) result.initial = state;

    // observe
    collisions.observe(state);
    if (navigation) navigation->observe(state);
    if (consensus) consensus->observe(state);
    if (flocking) flocking->observe(state, *network, collisions.step_robot_clearance());
    for (StepObserver* o : options.observers) o->observe(state, u);
    if (options.on_step) options.on_step(k);
    if (k == steps) break;
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw RunCancelled();

    // actuate and step
    backend->step(u, state);
    state.step = k + 1;
    state.time = static_cast<double>(k + 1) * world.time.dt;
    check_state(state);
  }
  backend->finish();

  result.final = state;
  result.final_controls = u;
  result.collisions = collisions.report();
  if (world.physics == Physics::box2d) result.box2d = cross_check(result.collisions, backend->contact_begins());
  if (navigation) result.navigation = navigation->finish(state);
  if (consensus) result.consensus = consensus->finish(state);
  if (flocking) result.flocking = flocking->finish(state);
  result.warnings = backend->warnings();
  return result;
}

}  // namespace swarmbox
