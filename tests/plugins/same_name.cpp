// Built twice, as two libraries registering one name: the second load is refused naming both.
#include <swarmbox/controller.hpp>

namespace {

struct Idle : swarmbox::Controller {
  explicit Idle(const swarmbox::ControllerParams&) {}
  void compute(const swarmbox::World&, const swarmbox::State&, swarmbox::Controls&) override {}
};

const bool registered = (swarmbox::register_controller<Idle>("shared_name"), true);

}  // namespace
