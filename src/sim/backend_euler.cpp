#include "backend_euler.hpp"

#include <algorithm>
#include <cmath>

#include "swarmbox/sim/drive.hpp"
#include "swarmbox/sim/dynamics.hpp"
#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {

EulerBackend::EulerBackend(const World& world) : world_(world) {
  double_integrators_ = std::all_of(world.robots.begin(), world.robots.end(),
                                    [](const Robot& r) { return r.model == Model::double_integrator; });
}

namespace {

// euler_step of double integrators over [first, last), as arrays: p += dt v, v += dt u, the speed
// ‖v‖, the heading noted — the same operations in the same order, so the same bits, in loops the
// compiler vectorises (robot by robot through the model's switch it cost as much as the law's walk
// at 1,000 robots)
void double_integrator_steps(double dt, std::size_t first, std::size_t last, const Controls& u, State& s,
                             PendingHeadings* pending) {
  double* __restrict x = s.x.data();  // the state's columns never overlap
  double* __restrict y = s.y.data();
  double* __restrict vx = s.vx.data();
  double* __restrict vy = s.vy.data();
  double* __restrict speed = s.speed.data();
  const double* __restrict ux = u.ux.data();
  const double* __restrict uy = u.uy.data();
  for (std::size_t i = first; i < last; ++i) {
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    vx[i] = vx[i] + dt * ux[i];
    vy[i] = vy[i] + dt * uy[i];
    speed[i] = norm({vx[i], vy[i]});
  }
  if (pending) {
    pending->note_moving(first, last, vx, vy);
    return;
  }
  for (std::size_t i = first; i < last; ++i)
    if (vx[i] != 0.0 || vy[i] != 0.0) s.heading[i] = std::atan2(vy[i], vx[i]);
}

}  // namespace

void EulerBackend::step(const Controls& u, State& state) {
  const double dt = world_.time.dt;
  // each robot's step reads and writes only its own state: split over the workers
  parallel_for(state.size(), [&](std::size_t first, std::size_t last) {
    if (double_integrators_) return double_integrator_steps(dt, first, last, u, state, pending_);
    for (std::size_t i = first; i < last; ++i) euler_step(world_.robots[i].model, dt, i, u, state, drive_of(world_, i), pending_);
  }, double_integrators_ ? kParallelLightFrom : kParallelFrom);
}

}  // namespace swarmbox
