#pragma once
// State: everything that changes during a run, stored per robot as arrays (structure of arrays),
// so that the per-step loops stream through memory.
#include <cstdint>
#include <vector>

#include "swarmbox/vec2.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

struct State {
  std::int64_t step = 0;
  double time = 0.0;            ///< step · dt [s]
  std::vector<double> x, y;     ///< position [m]
  std::vector<double> vx, vy;   ///< velocity [m/s]; for single integrators the velocity applied at this step
  std::vector<double> speed;    ///< ‖v‖ (unicycle: its v state, may be negative) [m/s]
  std::vector<double> heading;  ///< unicycle θ; integrators: direction of velocity (kept when at rest) [rad]

  std::size_t size() const { return x.size(); }
  Vec2 position(std::size_t i) const { return {x[i], y[i]}; }
  Vec2 velocity(std::size_t i) const { return {vx[i], vy[i]}; }
};

/// Control inputs at one step: (ux, uy) for integrators, (u₁, u₂) for unicycles.
struct Controls {
  std::vector<double> ux, uy;
  std::size_t size() const { return ux.size(); }
};

/// The state at step 0, from each robot's initial conditions.
State initial_state(const World& world);

}  // namespace swarmbox
