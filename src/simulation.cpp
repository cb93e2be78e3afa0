#include "swarmbox/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>

#include "sim/simulation_impl.hpp"
#include "swarmbox/analysis/start_warnings.hpp"
#include "swarmbox/control/builtin.hpp"
#include "swarmbox/run_result.hpp"
#include "swarmbox/sim/backend.hpp"
#include "swarmbox/control/unicycle_mapping.hpp"
#include "swarmbox/sim/drive.hpp"
#include "swarmbox/sim/dynamics.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/sim/parallel.hpp"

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

// Beyond this a number's square overflows: every distance, speed and metric of it is infinite
constexpr double kLargestSquarable = 1e150;

bool sound(double v) { return std::abs(v) < kLargestSquarable; }  // false for NaN and ±∞ too

void check_state(const State& s) {
  // the first robot (by id) that is not finite: each worker stops at the first of its own robots
  const std::size_t n = s.size();
  std::atomic<std::size_t> first_bad{n};
  parallel_for(n, [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) {
      // below the bound, speeds (√(vx² + vy²)) and distances are finite too
      if (sound(s.x[i]) && sound(s.y[i]) && sound(s.vx[i]) && sound(s.vy[i])) continue;
      for (std::size_t seen = first_bad.load(); i < seen && !first_bad.compare_exchange_weak(seen, i);) {
      }
      return;
    }
  }, kParallelLightFrom);
  if (const std::size_t i = first_bad.load(); i < n) {
    std::ostringstream what;
    what << "a non-finite state p = (" << s.x[i] << ", " << s.y[i] << "), v = (" << s.vx[i] << ", " << s.vy[i]
         << ") (beyond 1e150 counts: its square, and every distance and metric of it, is infinite)";
    throw NumericalBlowUp(s.step, s.time, i, what.str());
  }
}

}  // namespace

NumericalBlowUp::NumericalBlowUp(std::int64_t step_, double time, std::size_t robot_, const std::string& what)
    : std::runtime_error(blow_up_message(step_, time, robot_, what)), step(step_), robot(robot_) {}

Simulation::Impl::Impl(World w)
    : world(std::move(w)),
      state(initial_state(world)),
      u(state.size()),
      initial(state),
      last_controls(state.size()),  // sized now, as u is: copied into at every step
      pending(state.size()),
      split(state.size()),
      collisions(world),
      plan(plan_analyses(world)) {
  backend = make_backend(world, state);
  backend->defer_headings(&pending);
  if (world.network) network.emplace(*world.network, state.size(), world.seed);
  if (world.sensing) sensing_noise.emplace(world.seed, 0x73656e7365ull);  // a stream of its own
  if (world.mapping) {
    law_world = world;
    for (Robot& r : law_world->robots) r.model = Model::single_integrator;
    law_u = Controls(state.size());
  }
  controller = make_controller(law_world ? *law_world : world, network ? &*network : nullptr);
  // groups with a law of their own: each law sees the whole world, and drives its group's rows
  for (const GroupController& g : world.group_controllers) {
    auto own = std::make_unique<World>(law_world ? *law_world : world);
    own->controller = g.spec;
    own->group_controllers.clear();
    GroupLaw law;
    for (std::size_t i = 0; i < world.robots.size(); ++i)
      if (world.robots[i].group == g.group) law.robots.push_back(i);
    law.controller = make_controller(*own, network ? &*network : nullptr);
    law.world = std::move(own);
    law.u = Controls(state.size());
    group_laws.push_back(std::move(law));
  }
  if (world.safety) safety.emplace(world);
  if (const auto* custom = std::get_if<CustomControllerSpec>(&world.controller)) {
    custom_type = custom->type;
    const std::string origin = controller_origin(custom->type);
    running_note = "controller '" + custom->type + "'" + (origin.empty() ? "" : " of plugin " + origin);
  }
  // the built-in laws read an integrator's position and velocity, never its heading
  law_reads_headings = !custom_type.empty() || !group_laws.empty() || law_world || safety;
  footprints_read_headings = has_footprint_offsets(world);
  velocity_commanded = std::any_of(world.robots.begin(), world.robots.end(), [](const Robot& r) {
    return r.model == Model::single_integrator || is_kinematic_unicycle(r.model);
  });
  // a walk over the radius network sees the robots where the collision monitor checks them when the
  // law hears the true state at its axles: then the walk's pairs serve the monitor too
  const bool ideal_sensing = !world.sensing || (world.sensing->position_noise == 0.0 && world.sensing->velocity_noise == 0.0);
  if (network && world.network->type == NetworkSpec::Type::radius && world.network->delay == 0 && ideal_sensing &&
      !law_world && !footprints_read_headings) {
    std::vector<double> radius;
    for (const Robot& r : world.robots) radius.push_back(r.radius);
    network->check_contacts(std::move(radius));
  }
  // analyses attach by the question (analysis_plan.hpp), built-in or registered alike
  const auto attach = [&](const std::string& name) {
    const AnalysisFactory make = find_analysis(name);
    if (!make)
      throw std::invalid_argument("the world's analysis '" + name +
                                  "' is no longer registered (unregister_analysis after the world loaded)");
    std::unique_ptr<Analysis> analysis = make(world, plan);
    if (!analysis) throw std::invalid_argument("the '" + name + "' analysis's factory returned no analysis");
    analyses.push_back(std::move(analysis));
  };
  if (plan.navigation) attach("navigation");
  if (plan.arrival) attach("arrival");
  if (plan.formation) attach("formation");
  if (plan.consensus) attach("consensus");
  if (plan.flocking) attach("flocking");
  attach("metrics");
  for (const std::string& name : plan.registered) attach(name);
  if (world.expect) attach("expectations");
}

void Simulation::Impl::ensure_running() const {
  if (failure) throw std::logic_error("the run stopped at step " + std::to_string(state.step) + ": " + *failure);
  if (finished)
    throw std::logic_error("the run is over: its final state (step " + std::to_string(state.step) +
                           ") has been observed");
}

void Simulation::Impl::sense() {
  if (network && sensed_step != state.step) network->update(perceived());
  sensed_step = state.step;
}

const State& Simulation::Impl::perceived() {
  const std::int64_t delay = world.network ? world.network->delay : 0;
  const bool noisy = world.sensing && (world.sensing->position_noise > 0.0 || world.sensing->velocity_noise > 0.0);
  if (delay == 0 && !noisy) return state;
  if (perceived_step == state.step) return sensed;
  perceived_step = state.step;
  if (law_reads_headings) settle_headings();  // what is heard now is what the law reads later
  if (delay > 0) {
    past.push_back(state);
    while (static_cast<std::int64_t>(past.size()) > delay + 1) past.pop_front();
    sensed = past.front();  // state 0 until the first message has arrived
    sensed.step = state.step;  // what is late is what was heard, not the clock
    sensed.time = state.time;
  } else {
    sensed = state;
  }
  if (noisy) {
    const double sp = world.sensing->position_noise, sv = world.sensing->velocity_noise;
    for (std::size_t i = 0; i < sensed.size(); ++i) {  // in robot order: the same draws on any number of threads
      if (sp > 0.0) sensed.x[i] += sensing_noise->normal(0.0, sp), sensed.y[i] += sensing_noise->normal(0.0, sp);
      if (sv > 0.0) sensed.vx[i] += sensing_noise->normal(0.0, sv), sensed.vy[i] += sensing_noise->normal(0.0, sv);
    }
  }
  return sensed;
}

void Simulation::Impl::compute_own_controls(Controls& out) {
  if (!controller && group_laws.empty())
    throw std::logic_error("the world names no controller: give the controls yourself, step(u)");
  if (law_reads_headings) settle_headings();
  sense();
  const State& seen = perceived();
  if (!law_world) return compute_law(world, seen, out);
  // through the mapping: the law moves the points l ahead of the axles (or the axles, for the
  // heading map) as single integrators; a barrier filters what it asks before the map
  const double l = world.mapping->offset();
  law_state = seen;
  for (std::size_t i = 0; i < state.size(); ++i) {
    const Vec2 q = projected_point(seen.position(i), seen.heading[i], l);
    law_state.x[i] = q.x;
    law_state.y[i] = q.y;
  }
  compute_law(*law_world, law_state, law_u);
  if (safety && !world.safety->on_inputs) {
    check_controls(state, law_u);
    safety->apply_to_law(law_state, law_u);
    filtered_at = state.step;
  }
  for (std::size_t i = 0; i < state.size(); ++i) {
    const Model model = world.robots[i].model;
    out.set(i, input_for(drive_of(world, i), model, map_to_unicycle(*world.mapping, seen.heading[i], law_u[i])));
  }
}

void Simulation::Impl::compute_law(const World& law_world_, const State& law_state_, Controls& out) {
  if (controller) compute_world_law(law_world_, law_state_, out);
  for (GroupLaw& g : group_laws) {
    g.controller->compute(*g.world, law_state_, g.u);
    for (std::size_t i : g.robots) out.set(i, g.u[i]);
  }
}

void Simulation::Impl::compute_world_law(const World& law_world_, const State& law_state_, Controls& out) {
  const std::size_t n = law_state_.size();
  if (custom_type.empty()) {
    controller->compute(law_world_, law_state_, out);
    return;
  }
  // a user's law: whatever it throws is this run's error, and its controls are checked for size
  try {
    const RunningController running(running_note.c_str());
    controller->compute(law_world_, law_state_, out);
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    throw std::runtime_error("the '" + custom_type + "' controller threw an exception that is not a std::exception at step " +
                             std::to_string(state.step));
  }
  if (out.ux.size() != n || out.uy.size() != n) {
    const std::string sizes = std::to_string(out.ux.size()) + " and " + std::to_string(out.uy.size());
    out.ux.resize(n);  // the next call gets a buffer of the right size again
    out.uy.resize(n);
    throw std::runtime_error("the '" + custom_type + "' controller resized its controls to " + sizes +
                             " inputs at step " + std::to_string(state.step) + "; the world has " +
                             std::to_string(n) + " robots: fill u.ux[i], u.uy[i] without resizing");
  }
}

void Simulation::Impl::advance(const Controls& nominal, bool own) {
  try {
    check_controls(state, nominal);
    // a mapped law's controls were filtered before the map (compute_own_controls)
    const bool filter = safety && !(own && filtered_at == state.step);
    if (filter) safety->apply(state, nominal, filtered);
    const Controls& controls = filter ? filtered : nominal;  // what the robots get, and every record
    const std::int64_t k = state.step;
    if (velocity_commanded)
      parallel_for(state.size(), [&](std::size_t first, std::size_t last) {
        for (std::size_t i = first; i < last; ++i)
          apply_commanded_velocity(world.robots[i].model, i, controls, state, drive_of(world, i), &pending);
      });
    headings_noted = true;
    if (k == 0 || k == world.time.steps || headings_read_at(k)) settle_headings();
    if (k == 0) initial = state;

    // observe
    collisions.observe(state, network ? network->walked_contacts() : nullptr);
    observe_analyses(controls, own);
    for (StepObserver* o : observers) o->observe(state, controls);
    last_controls = controls;
    observed_any = true;
    if (k == world.time.steps) {
      backend->finish();
      finished = true;
      return;
    }

    // actuate and step
    backend->step(controls, state);
    headings_noted = true;
    state.step = k + 1;
    state.time = static_cast<double>(k + 1) * world.time.dt;
    check_state(state);
  } catch (const std::exception& e) {  // a blow-up, a metric's failure: the run cannot go on
    failure = e.what();
    throw;
  }
}

void Simulation::Impl::settle_headings() {
  if (!headings_noted) return;
  pending.settle(state);
  headings_noted = false;
}

bool Simulation::Impl::headings_read_at(std::int64_t k) const {
  if (law_reads_headings || footprints_read_headings) return true;
  for (const std::unique_ptr<Analysis>& analysis : analyses)
    if (analysis->reads_headings(k)) return true;
  for (const StepObserver* o : observers)
    if (o->reads_headings(k)) return true;
  return false;
}

void Simulation::Impl::step_own() {
  ensure_running();
  const std::int64_t k = state.step;
  const SerialScope alone(split.serial_at(k));
  const auto start = std::chrono::steady_clock::now();
  compute_own_controls(u);
  advance(u, true);
  if (split.trial_at(k)) split.took(k, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

void Simulation::Impl::observe_analyses(const Controls& controls, bool own) {
  Controller* law = own && world.driven_by.empty() ? controller.get() : nullptr;
  const Observation now{world, state, controls, network ? &*network : nullptr, collisions, law};
  std::optional<RunningController> running;  // the metrics analysis calls a user law's metrics()
  if (law && !custom_type.empty()) running.emplace(running_note.c_str());
  try {
    for (const std::unique_ptr<Analysis>& analysis : analyses) analysis->observe(now);
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    throw std::runtime_error("an analysis (or the controller's metrics()) threw an exception that is not a "
                             "std::exception at step " + std::to_string(state.step));
  }
}

Simulation::Simulation(World world) : impl_(std::make_unique<Impl>(std::move(world))) {}

Simulation::Simulation(World world, const OutputOptions& outputs) : Simulation(std::move(world)) {
  record_outputs(outputs);
}

Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

const World& Simulation::world() const {
  return impl_->world;
}

const State& Simulation::state() const {
  impl_->settle_headings();  // what the caller sees is whole
  return impl_->state;
}

std::int64_t Simulation::steps() const {
  return impl_->world.time.steps;
}

bool Simulation::done() const {
  return impl_->finished;
}

void Simulation::step() {
  const Impl::SettleOnExit settle{*impl_};
  impl_->step_own();
}

void Simulation::drive_with(std::string label) {
  impl_->world.driven_by = std::move(label);
}

void Simulation::step(const Controls& u) {
  impl_->ensure_running();
  if (impl_->world.driven_by.empty()) impl_->world.driven_by = "caller's controls";
  if (u.ux.size() != size() || u.uy.size() != size())
    throw std::invalid_argument("step(u): u has " + std::to_string(u.ux.size()) + " and " +
                                std::to_string(u.uy.size()) + " inputs, the world " + std::to_string(size()) +
                                " robots");
  const Impl::SettleOnExit settle{*impl_};
  impl_->sense();  // observers (metrics on a radius network) read the network too
  impl_->advance(u, false);
}

void Simulation::run(const RunOptions& options) {
  const Impl::SettleOnExit settle{*impl_};
  for (StepObserver* o : options.observers) add_observer(*o);
  while (!done()) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw RunCancelled();
    const std::int64_t k = impl_->state.step;
    impl_->step_own();  // headings settled where read (state() settles them for on_step)
    if (options.on_step) options.on_step(k);
  }
}

Controls Simulation::controls() {
  Controls u(size());
  impl_->compute_own_controls(u);
  return u;
}

const Neighbors& Simulation::neighbors(double rho) {
  Impl& m = *impl_;
  if (m.network && m.network->spec().type == NetworkSpec::Type::radius && m.network->spec().rho == rho) {
    // the world's own network at this step: found once, for the caller and the run's metrics alike
    m.sense();
    m.found = m.network->neighbors();
    sort_rows(m.found);
  } else {
    m.search.find(m.state.x, m.state.y, rho, m.found, true);
  }
  return m.found;
}

void Simulation::pairs(double rho, NeighborPairs& out, bool distances) {
  Impl& m = *impl_;
  m.pair_search.find(m.state.x, m.state.y, rho, out, distances);
}

void Simulation::add_observer(StepObserver& observer) {
  impl_->observers.push_back(&observer);
}

const AnalysisPlan& Simulation::analyses() const {
  return impl_->plan;
}

const CollisionReport& Simulation::collisions() const {
  return impl_->collisions.report();
}

RunResult Simulation::result() const {
  impl_->settle_headings();
  const Impl& m = *impl_;
  RunResult r;
  r.initial = m.initial;
  r.final = m.state;
  r.final_controls = m.observed_any ? m.last_controls : Controls(size());
  r.collisions = m.collisions.report();
  if (m.safety) r.safety = m.safety->report();
  if (m.world.physics == Physics::box2d) r.box2d = cross_check(r.collisions, m.backend->contact_begins());
  for (const std::unique_ptr<Analysis>& analysis : m.analyses) analysis->conclude(m.state, r);
  // whose predictions they are depends on who drove the run, known by now (drive_with, step(u))
  const AnalysisPlan labels = plan_analyses(m.world);
  if (r.consensus) r.consensus->prediction_of = labels.consensus_prediction_of;
  if (r.flocking) r.flocking->prediction_of = labels.flocking_prediction_of;
  r.findings = findings_of(m.world, r);
  r.warnings = start_warnings(m.world);
  // bodies that overlap at t = 0: their contacts are the start's, not the law's
  std::size_t at_start = 0;
  const PairContacts* first = nullptr;
  for (const PairContacts& p : r.collisions.pairs)
    if (p.first_step == 0 && ++at_start == 1) first = &p;
  if (at_start > 0) {
    const std::string other = first->pair.kind == PairKind::robot_robot    ? "robot " + std::to_string(first->pair.b)
                              : first->pair.kind == PairKind::robot_wall ? "a wall"
                                                                         : "obstacle " + std::to_string(first->pair.b);
    r.warnings.push_back(std::to_string(at_start) + (at_start == 1 ? " pair of bodies overlaps" : " pairs of bodies overlap") +
                         " at the start (t = 0), the first robot " + std::to_string(first->pair.a) + " and " + other +
                         ": those contacts come from the initial positions, not the law; spread the start");
  }
  for (const std::string& w : m.backend->warnings()) r.warnings.push_back(w);
  return r;
}

RunResult simulate(const World& world, const RunOptions& options) {
  Simulation sim(world);
  sim.run(options);
  return sim.result();
}

}  // namespace swarmbox
