#include "swarmbox/control/builtin.hpp"

#include <type_traits>

#include "swarmbox/control/consensus.hpp"
#include "swarmbox/control/flocking.hpp"
#include "swarmbox/control/navigation.hpp"

namespace swarmbox {

void compute_controls(const World& world, const State& state, const Network* network, Controls& u) {
  std::visit(
      [&](const auto& spec) {
        using Spec = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<Spec, PotentialFieldSpec>) {
          potential_field_controls(spec, world, state, u);
        } else if constexpr (std::is_same_v<Spec, ConsensusSpec>) {
          consensus_controls(spec, state, *network, u);  // the loader guarantees the network
        } else if constexpr (std::is_same_v<Spec, FlockingSpec>) {
          flocking_controls(spec, state, *network, u);
        }
      },
      world.controller);
}

}  // namespace swarmbox
