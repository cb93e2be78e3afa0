#include "rendezvous.hpp"

#include <cmath>

using namespace swarmbox;

Rendezvous::Rendezvous(const ControllerParams& p)
    : gain_(p.number("gain", 1.0)),
      rho_(p.number("rho")),
      avoid_(p.number("avoid", 0.5)),
      safety_(p.number("safety", 0.3)),
      vmax_(p.number("vmax", 1.0)) {
  if (rho_ <= 0.0) p.fail("rho", "must be > 0");
  if (safety_ <= 0.0) p.fail("safety", "must be > 0");
  if (vmax_ <= 0.0) p.fail("vmax", "must be > 0");
}

void Rendezvous::compute(const World& world, const State& s, Controls& u) {
  const Neighbors near = neighbors(s, rho_);
  for (std::size_t i = 0; i < s.size(); ++i) {
    Vec2 ui;
    for (std::uint32_t e = near.begin[i]; e < near.begin[i + 1]; ++e) {
      const std::uint32_t j = near.index[e];
      const Vec2 d = s.position(j) - s.position(i);
      ui += gain_ * d;  // towards j
      const double distance = norm(d);
      const double clearance = distance - world.robots[i].radius - world.robots[j].radius;
      if (clearance < safety_ && distance > 0.0)
        ui += (-avoid_ * (1.0 / std::max(clearance, 1e-3) - 1.0 / safety_) / distance) * d;  // away from j
    }
    const double speed = norm(ui);
    if (speed > vmax_) ui = (vmax_ / speed) * ui;
    u.set(i, ui);
  }
}

void register_rendezvous() {
  register_controller<Rendezvous>("rendezvous");
}
