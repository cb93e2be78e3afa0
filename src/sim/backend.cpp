#include "swarmbox/sim/backend.hpp"

#include "backend_box2d.hpp"
#include "backend_euler.hpp"

namespace swarmbox {

const std::vector<BodyPair>& Backend::contact_begins() const {
  static const std::vector<BodyPair> none;
  return none;
}

std::unique_ptr<Backend> make_backend(const World& world, const State& initial) {
  if (world.physics == Physics::euler) return std::make_unique<EulerBackend>(world);
  return std::make_unique<Box2DBackend>(world, initial);
}

}  // namespace swarmbox
