#include "swarmbox/control/builtin.hpp"

#include <stdexcept>
#include <type_traits>

#include "swarmbox/control/consensus.hpp"
#include "swarmbox/control/flocking.hpp"
#include "swarmbox/control/go_to_goal.hpp"
#include "swarmbox/control/navigation.hpp"

namespace swarmbox {
namespace {

class BuiltinController final : public Controller {
 public:
  explicit BuiltinController(const Network* network) : network_(network) {}
  void compute(const World& world, const State& state, Controls& u) override {
    compute_controls(world, state, network_, u);
  }

 private:
  const Network* network_;
};

// flocking keeps what it precomputes (the obstacle grid) for the whole run
class FlockingController final : public Controller {
 public:
  FlockingController(const World& world, const FlockingSpec& spec, const Network* network)
      : law_(spec, world.obstacles), network_(network) {}
  void compute(const World&, const State& state, Controls& u) override { law_.compute(state, *network_, u); }

 private:
  FlockingLaw law_;
  const Network* network_;
};

// go_to_goal round waypoints: each robot remembers which it is heading for
class WaypointController final : public Controller {
 public:
  explicit WaypointController(const GoToGoalSpec& spec) : spec_(spec) {}
  void compute(const World& world, const State& state, Controls& u) override {
    next_.resize(state.size(), 0);
    for (std::size_t i = 0; i < state.size(); ++i) spec_.goals[i] = spec_.waypoints[next_[i]];
    go_to_goal_controls(spec_, world, state, u);
    // on to the next once within tolerance of this one (the law above still aimed at this one)
    for (std::size_t i = 0; i < state.size(); ++i)
      if (norm(state.position(i) - spec_.goals[i]) < spec_.tolerance) next_[i] = (next_[i] + 1) % spec_.waypoints.size();
  }

 private:
  GoToGoalSpec spec_;
  std::vector<std::size_t> next_;
};

// the hybrid pose law remembers which robots are approaching
class GoToPoseController final : public Controller {
 public:
  explicit GoToPoseController(const GoToPoseSpec& spec) : law_(spec) {}
  void compute(const World& world, const State& state, Controls& u) override { law_.compute(world, state, u); }

 private:
  GoToPoseLaw law_;
};

}  // namespace

void compute_controls(const World& world, const State& state, const Network* network, Controls& u) {
  std::visit(
      [&](const auto& spec) {
        using Spec = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<Spec, PotentialFieldSpec>) {
          potential_field_controls(spec, world, state, u);
        } else if constexpr (std::is_same_v<Spec, ConsensusSpec>) {
          consensus_controls(spec, state, *network, u);  // the loader guarantees the network
        } else if constexpr (std::is_same_v<Spec, FlockingSpec>) {
          flocking_controls(spec, world.obstacles, state, *network, u);
        } else if constexpr (std::is_same_v<Spec, GoToGoalSpec>) {
          go_to_goal_controls(spec, world, state, u);
        } else if constexpr (std::is_same_v<Spec, FormationSpec>) {
          formation_controls(spec, state, *network, u);  // the loader guarantees the network
        } else if constexpr (std::is_same_v<Spec, GoToPoseSpec>) {
          GoToPoseLaw(spec).compute(world, state, u);  // a fresh law: every hybrid robot approaching
        } else {
          throw std::logic_error("the world's controller '" + controller_type(world.controller) + "' is not built in");
        }
      },
      world.controller);
}

std::unique_ptr<Controller> make_controller(const World& world, const Network* network) {
  if (std::holds_alternative<NoController>(world.controller)) return nullptr;
  if (const auto* custom = std::get_if<CustomControllerSpec>(&world.controller)) {
    std::unique_ptr<Controller> c;
    try {
      c = custom->factory(custom->params);
    } catch (const std::exception&) {
      throw;
    } catch (...) {
      throw std::runtime_error("the '" + custom->type + "' controller's factory threw an exception that is not a std::exception");
    }
    if (!c) throw std::runtime_error("the '" + custom->type + "' controller's factory returned no controller");
    return c;
  }
  if (const auto* flocking = std::get_if<FlockingSpec>(&world.controller))
    return std::make_unique<FlockingController>(world, *flocking, network);
  if (const auto* pose = std::get_if<GoToPoseSpec>(&world.controller))
    return std::make_unique<GoToPoseController>(*pose);
  if (const auto* goal = std::get_if<GoToGoalSpec>(&world.controller); goal && !goal->waypoints.empty())
    return std::make_unique<WaypointController>(*goal);
  return std::make_unique<BuiltinController>(network);
}

}  // namespace swarmbox
