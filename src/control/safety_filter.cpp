#include "swarmbox/control/safety_filter.hpp"

#include "swarmbox/control/unicycle_mapping.hpp"
#include "swarmbox/sim/drive.hpp"

namespace swarmbox {
namespace {

// each robot's distance ahead of its axle at which the barrier sees it: 0 for single integrators
std::vector<double> offsets_of(const World& world, double l) {
  std::vector<double> offsets(world.robots.size(), 0.0);
  for (std::size_t i = 0; i < offsets.size(); ++i)
    if (is_kinematic_unicycle(world.robots[i].model)) offsets[i] = l;
  return offsets;
}

// unicycle inputs are filtered through a projected point: the barrier's l, or the default when the
// world's mapping sees the robots at their axles (a heading map has no inverse)
double native_offset(const BarrierSpec& spec) {
  return spec.projection_distance > 0.0 ? spec.projection_distance : BarrierSpec{}.projection_distance;
}

}  // namespace

SafetyFilter::SafetyFilter(const World& world)
    : world_(world),
      law_barrier_(*world.safety, world.arena, offsets_of(world, world.safety->projection_distance)),
      native_barrier_(*world.safety, world.arena, offsets_of(world, native_offset(*world.safety))) {
  report_.spec = *world.safety;
  report_.cutoff = law_barrier_.cutoff();
}

void SafetyFilter::apply(const State& s, const Controls& nominal, Controls& out) {
  const std::size_t n = s.size();
  const double l = native_offset(*world_.safety);
  qx_.resize(n);
  qy_.resize(n);
  u_.resize(n);
  // every robot as a single integrator: itself, or the point l ahead of a unicycle's axle
  for (std::size_t i = 0; i < n; ++i) {
    const Model model = world_.robots[i].model;
    if (is_kinematic_unicycle(model)) {
      const Vec2 q = projected_point(s.position(i), s.heading[i], l);
      qx_[i] = q.x;
      qy_[i] = q.y;
      const DriveSpec& d = drive_of(world_, i);
      const Vec2 in = nominal[i];
      const UnicycleVelocity vw = model == Model::differential_drive && d.wheel_inputs
                                      ? from_wheel_speeds(d, in.x, in.y)
                                      : UnicycleVelocity{in.x, in.y};
      u_[i] = unicycle_to_si(s.heading[i], vw, l);
    } else {
      qx_[i] = s.x[i];
      qy_[i] = s.y[i];
      u_[i] = nominal[i];
    }
  }
  native_barrier_.filter(qx_, qy_, u_, outcomes_);
  out = nominal;
  record(s.step);
  for (std::size_t i = 0; i < n; ++i) {
    if (outcomes_[i].change <= kSafetyChangeTolerance) continue;  // the input stays exactly as given
    const Model model = world_.robots[i].model;
    if (is_kinematic_unicycle(model))
      out.set(i, input_for(drive_of(world_, i), model, si_to_unicycle(s.heading[i], u_[i], l)));
    else
      out.set(i, u_[i]);
  }
}

void SafetyFilter::apply_to_law(const State& law_state, Controls& law_u) {
  const std::size_t n = law_state.size();
  u_.resize(n);
  for (std::size_t i = 0; i < n; ++i) u_[i] = law_u[i];
  law_barrier_.filter(law_state.x, law_state.y, u_, outcomes_);
  record(law_state.step);
  for (std::size_t i = 0; i < n; ++i)
    if (outcomes_[i].change > kSafetyChangeTolerance) law_u.set(i, u_[i]);
}

void SafetyFilter::record(std::int64_t step) {
  bool changed = false;
  for (std::size_t i = 0; i < outcomes_.size(); ++i) {
    const BarrierOutcome& o = outcomes_[i];
    if (o.infeasible) {
      if (!report_.first_infeasible_step) {
        report_.first_infeasible_step = step;
        report_.first_infeasible_robot = i;
      }
      ++report_.infeasible;
    }
    if (o.change <= kSafetyChangeTolerance) continue;
    changed = true;
    ++report_.robot_steps_changed;
    report_.total_change += o.change;
    if (o.change > report_.max_change) {
      report_.max_change = o.change;
      report_.max_change_step = step;
      report_.max_change_robot = i;
    }
  }
  ++report_.steps;
  if (changed) ++report_.steps_changed;
}

}  // namespace swarmbox
