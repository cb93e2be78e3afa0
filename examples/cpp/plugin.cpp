// The controller as a plugin of the swarmbox program: it registers itself as the library loads,
//   swarmbox run --plugin ./librendezvous_plugin.so rendezvous.yaml --fail-on-collision
#include "rendezvous.hpp"

namespace {
const bool registered = (register_rendezvous(), true);
}  // namespace
