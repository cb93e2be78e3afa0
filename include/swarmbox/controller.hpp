#pragma once
// Controllers of the user's own. Subclass Controller, register a factory under a name, and a world
// file can say `controller: {type: that_name, ...}`: swarmbox run, the Python module and
// Simulation all drive it like a built-in law.
//
//   struct Rendezvous : swarmbox::Controller {
//     explicit Rendezvous(const swarmbox::ControllerParams& p) : gain(p.number("gain", 1.0)) {}
//     void compute(const World& w, const State& s, Controls& u) override { ... }
//     double gain;
//   };
//   swarmbox::register_controller<Rendezvous>("rendezvous");
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swarmbox/controller_params.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

class Controller {
 public:
  virtual ~Controller() = default;
  /// Fills u(k), already sized to the robot count, from the state at step k. A controller may
  /// keep state of its own between calls: one instance drives one run.
  virtual void compute(const World& world, const State& state, Controls& u) = 0;
};

// ControllerFactory (world.hpp) builds a controller from its keys. It is called when a world
// naming it loads (to validate the keys) and again for each Simulation of that world, so it should
// read every key it uses.

/// Makes `name` a controller type for world files. Registering a name again replaces its factory;
/// the built-in names (potential_field, consensus, flocking) are refused (std::invalid_argument),
/// as are names that are not identifiers. Thread-safe.
void register_controller(const std::string& name, ControllerFactory factory);

/// The same, for a Controller subclass constructible from its params.
template <class C>
void register_controller(const std::string& name) {
  register_controller(name,
                      [](const ControllerParams& p) -> std::unique_ptr<Controller> { return std::make_unique<C>(p); });
}

/// Removes a registered type; false when it was not registered.
bool unregister_controller(const std::string& name);

/// The registered types, sorted.
std::vector<std::string> registered_controllers();

/// The factory registered under `name`, or an empty function.
ControllerFactory find_controller(const std::string& name);

}  // namespace swarmbox
