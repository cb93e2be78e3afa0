#include "backend_euler.hpp"

#include "swarmbox/sim/drive.hpp"
#include "swarmbox/sim/dynamics.hpp"
#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {

void EulerBackend::step(const Controls& u, State& state) {
  const double dt = world_.time.dt;
  // each robot's step reads and writes only its own state: split over the workers
  parallel_for(state.size(), [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) euler_step(world_.robots[i].model, dt, i, u, state, drive_of(world_, i), pending_);
  });
}

}  // namespace swarmbox
