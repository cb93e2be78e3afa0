#include "swarmbox/control/controller.hpp"

#include <type_traits>

#include "swarmbox/control/navigation.hpp"

namespace swarmbox {

void compute_controls(const World& world, const State& state, Controls& u) {
  std::visit(
      [&](const auto& spec) {
        using Spec = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<Spec, PotentialFieldSpec>) {
          potential_field_controls(spec, world, state, u);
        }
      },
      world.controller);
}

}  // namespace swarmbox
