#include "swarmbox/world.hpp"

namespace swarmbox {

const char* to_string(Model model) {
  switch (model) {
    case Model::single_integrator:
      return "single_integrator";
    case Model::unicycle:
      return "unicycle";
    case Model::double_integrator:
      return "double_integrator";
  }
  return "?";
}

const char* to_string(Physics physics) {
  return physics == Physics::box2d ? "box2d" : "euler";
}

}  // namespace swarmbox
