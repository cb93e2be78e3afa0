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
#include "swarmbox/metric.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

class Controller {
 public:
  virtual ~Controller() = default;
  /// Fills u(k), already sized to the robot count, from the state at step k. A controller may
  /// keep state of its own between calls: one instance drives one run.
  virtual void compute(const World& world, const State& state, Controls& u) = 0;
  /// Quantities of the law's own at this state (a formation's error, an estimate it keeps), each
  /// carried like a registered metric (metric.hpp); the same names, in the same order, every call.
  virtual MetricValues metrics(const World& world, const State& state) {
    (void)world, (void)state;
    return {};
  }
  /// The names metrics() reports, declared before the first step (read when the world loads): a
  /// study makes each a column (NAME_final, _mean, _min, _max) before its first run. A law that
  /// declares them must report exactly these, in this order.
  virtual std::vector<std::string> metric_names() const { return {}; }
};

// ControllerFactory (world.hpp) builds a controller from its keys. It is called when a world
// naming it loads (to validate the keys) and again for each Simulation of that world, so it should
// read every key it uses.

/// Makes `name` a controller type for world files. A name registered already is refused
/// (std::invalid_argument naming who registered it: unregister it first to replace it), and so are
/// the built-in names (potential_field, consensus, flocking) and names that are not identifiers.
/// Thread-safe. While a PluginLoad is open on this thread the error is collected there instead of
/// thrown: a throw from a library's static initializer would end the process.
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

/// Where `name` was registered: the plugin library's path, or "" (the program itself).
std::string controller_origin(const std::string& name);

/// A plugin library being loaded on this thread: the registrations its static initializers make
/// are attributed to it, and their errors kept for errors() instead of thrown.
class PluginLoad {
 public:
  explicit PluginLoad(std::string library);
  ~PluginLoad();
  PluginLoad(const PluginLoad&) = delete;
  PluginLoad& operator=(const PluginLoad&) = delete;
  const std::string& library() const { return library_; }
  const std::vector<std::string>& errors() const { return errors_; }
  void add_error(std::string error) { errors_.push_back(std::move(error)); }

 private:
  std::string library_;
  std::vector<std::string> errors_;
  PluginLoad* previous_;
};

/// The plugin being loaded on this thread, if any.
const PluginLoad* loading_plugin();

/// The registered controller whose compute() runs now, if any ("" when none): for the message a
/// crash handler prints. Text that lives while it runs, safe to read from a signal handler.
const char* running_controller();

/// Marks a registered controller as running for its scope (see running_controller()).
class RunningController {
 public:
  explicit RunningController(const char* description);
  ~RunningController();
  RunningController(const RunningController&) = delete;
  RunningController& operator=(const RunningController&) = delete;

 private:
  const char* previous_;
};

}  // namespace swarmbox
