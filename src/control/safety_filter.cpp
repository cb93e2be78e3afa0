#include "swarmbox/control/safety_filter.hpp"

#include "swarmbox/control/unicycle_mapping.hpp"
#include "swarmbox/sim/drive.hpp"

namespace swarmbox {
namespace {

std::vector<double> offsets_of(const World& world) {
  std::vector<double> l(world.robots.size(), 0.0);
  for (std::size_t i = 0; i < l.size(); ++i)
    if (is_kinematic_unicycle(world.robots[i].model)) l[i] = world.safety->projection_distance;
  return l;
}

}  // namespace

SafetyFilter::SafetyFilter(const World& world)
    : world_(world), barrier_(*world.safety, world.arena, offsets_of(world)) {
  report_.spec = *world.safety;
  report_.cutoff = barrier_.cutoff();
}

void SafetyFilter::apply(const State& s, const Controls& nominal, Controls& out) {
  const std::size_t n = s.size();
  const double l = world_.safety->projection_distance;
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
  barrier_.filter(qx_, qy_, u_, outcomes_);
  out = nominal;
  bool changed = false;
  for (std::size_t i = 0; i < n; ++i) {
    const BarrierOutcome& o = outcomes_[i];
    if (o.infeasible) {
      if (!report_.first_infeasible_step) {
        report_.first_infeasible_step = s.step;
        report_.first_infeasible_robot = i;
      }
      ++report_.infeasible;
    }
    if (o.change <= kSafetyChangeTolerance) continue;  // the input stays exactly as given
    changed = true;
    ++report_.robot_steps_changed;
    report_.total_change += o.change;
    if (o.change > report_.max_change) {
      report_.max_change = o.change;
      report_.max_change_step = s.step;
      report_.max_change_robot = i;
    }
    const Model model = world_.robots[i].model;
    if (is_kinematic_unicycle(model))
      out.set(i, input_for(drive_of(world_, i), model, si_to_unicycle(s.heading[i], u_[i], l)));
    else
      out.set(i, u_[i]);
  }
  ++report_.steps;
  if (changed) ++report_.steps_changed;
}

}  // namespace swarmbox
