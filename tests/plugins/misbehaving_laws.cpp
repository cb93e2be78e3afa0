// Laws that misbehave the ways a user's plugin can: one throws what is not a std::exception, one
// resizes its controls, one dereferences a null pointer, one never returns. swarmbox must make each
// that run's error (for the crash, say whose law crashed; for the endless one, die of a second
// Ctrl-C), never abort a study or read out of bounds.
#include <swarmbox/controller.hpp>

namespace {

struct ThrowsInt : swarmbox::Controller {
  explicit ThrowsInt(const swarmbox::ControllerParams& p) : at_step(p.integer("at_step", 3)) {}
  void compute(const swarmbox::World&, const swarmbox::State& s, swarmbox::Controls&) override {
    if (s.step >= at_step) throw 42;
  }
  std::int64_t at_step;
};

struct Resizes : swarmbox::Controller {
  explicit Resizes(const swarmbox::ControllerParams&) {}
  void compute(const swarmbox::World&, const swarmbox::State&, swarmbox::Controls& u) override {
    u.ux.assign(1, 0.0);
    u.uy.clear();
  }
};

struct Crashes : swarmbox::Controller {
  explicit Crashes(const swarmbox::ControllerParams&) {}
  void compute(const swarmbox::World&, const swarmbox::State&, swarmbox::Controls& u) override {
    volatile double* nowhere = nullptr;
    u.ux[0] = *nowhere;
  }
};

struct Spins : swarmbox::Controller {
  explicit Spins(const swarmbox::ControllerParams&) {}
  void compute(const swarmbox::World&, const swarmbox::State&, swarmbox::Controls&) override {
    for (volatile bool forever = true; forever;) {
    }
  }
};

const bool registered = (swarmbox::register_controller<ThrowsInt>("throws_int"),
                         swarmbox::register_controller<Resizes>("resizes_controls"),
                         swarmbox::register_controller<Crashes>("crashes"),
                         swarmbox::register_controller<Spins>("spins"), true);

}  // namespace
