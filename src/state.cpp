#include "swarmbox/state.hpp"

#include <cmath>

#include "swarmbox/sim/dynamics.hpp"

namespace swarmbox {

State initial_state(const World& world) {
  const std::size_t n = world.robots.size();
  State s;
  s.x.resize(n);
  s.y.resize(n);
  s.vx.assign(n, 0.0);
  s.vy.assign(n, 0.0);
  s.speed.assign(n, 0.0);
  s.heading.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Robot& r = world.robots[i];
    s.x[i] = r.init.position.x;
    s.y[i] = r.init.position.y;
    switch (r.model) {
      case Model::single_integrator:
        break;  // its velocity is the control, known once the controller has run
      case Model::unicycle:
        s.speed[i] = r.init.speed;
        s.heading[i] = r.init.heading;
        s.vx[i] = r.init.speed * std::cos(r.init.heading);
        s.vy[i] = r.init.speed * std::sin(r.init.heading);
        break;
      case Model::double_integrator:
        set_velocity(i, r.init.velocity, s);
        break;
    }
  }
  return s;
}

}  // namespace swarmbox
