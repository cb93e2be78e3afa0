// A plugin whose static initializer registers names it may not: a built-in one and one that is no
// identifier. Loading it must be a clear error (exit 2 naming the library), not std::terminate.
#include <swarmbox/controller.hpp>

namespace {

struct Idle : swarmbox::Controller {
  explicit Idle(const swarmbox::ControllerParams&) {}
  void compute(const swarmbox::World&, const swarmbox::State&, swarmbox::Controls&) override {}
};

const bool registered = (swarmbox::register_controller<Idle>("flocking"),
                         swarmbox::register_controller<Idle>("my law"), true);

}  // namespace
