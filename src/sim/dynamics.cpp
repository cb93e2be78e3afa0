#include "swarmbox/sim/dynamics.hpp"

#include <cmath>

#include "swarmbox/sim/drive.hpp"

namespace swarmbox {

void set_velocity(std::size_t i, Vec2 v, State& s, PendingHeadings* pending) {
  s.vx[i] = v.x;
  s.vy[i] = v.y;
  s.speed[i] = norm(v);
  // direction of motion; undefined at rest, so the last one is kept
  if (v.x == 0.0 && v.y == 0.0) return;
  if (pending)
    pending->note(i, v);
  else
    s.heading[i] = std::atan2(v.y, v.x);
}

void apply_commanded_velocity(Model model, std::size_t i, const Controls& u, State& s, const DriveSpec& drive,
                              PendingHeadings* pending) {
  // ṗ = u
  if (model == Model::single_integrator) set_velocity(i, {u.ux[i], u.uy[i]}, s, pending);
  // ṗ = v (cos θ, sin θ), with v after the drive's limits
  if (is_kinematic_unicycle(model)) {
    const double v = drive_velocity(drive, model, u[i]).v;
    s.speed[i] = v;
    s.vx[i] = v * std::cos(s.heading[i]);
    s.vy[i] = v * std::sin(s.heading[i]);
  }
}

void advance_internal(Model model, double dt, std::size_t i, const Controls& u, State& s, const DriveSpec& drive,
                      PendingHeadings* pending) {
  switch (model) {
    case Model::unicycle_kinematic:
    case Model::differential_drive: {
      // θ(k+1) = θ + dt·ω, kept in (−π, π] as Robotarium does
      const double theta = s.heading[i] + dt * drive_velocity(drive, model, u[i]).omega;
      s.heading[i] = std::atan2(std::sin(theta), std::cos(theta));
      return;
    }
    case Model::single_integrator:
      return;
    case Model::unicycle: {
      // v(k+1) = v + dt·u₁,  θ(k+1) = θ + dt·u₂
      s.speed[i] += dt * u.ux[i];
      s.heading[i] += dt * u.uy[i];
      s.vx[i] = s.speed[i] * std::cos(s.heading[i]);
      s.vy[i] = s.speed[i] * std::sin(s.heading[i]);
      return;
    }
    case Model::double_integrator:
      // v(k+1) = v + dt·u
      set_velocity(i, {s.vx[i] + dt * u.ux[i], s.vy[i] + dt * u.uy[i]}, s, pending);
      return;
  }
}

void euler_step(Model model, double dt, std::size_t i, const Controls& u, State& s, const DriveSpec& drive,
                PendingHeadings* pending) {
  // p(k+1) = p + dt·v(k)
  s.x[i] += dt * s.vx[i];
  s.y[i] += dt * s.vy[i];
  advance_internal(model, dt, i, u, s, drive, pending);
}

}  // namespace swarmbox
