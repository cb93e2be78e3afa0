#include "backend_euler.hpp"

#include "swarmbox/sim/dynamics.hpp"

namespace swarmbox {

void EulerBackend::step(const Controls& u, State& state) {
  const double dt = world_.time.dt;
  for (std::size_t i = 0; i < state.size(); ++i) euler_step(world_.robots[i].model, dt, i, u, state);
}

}  // namespace swarmbox
