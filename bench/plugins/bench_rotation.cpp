// The benchmark's law in C++, as a plugin: each robot turns about the swarm's centroid,
// u = k J (p - mean(p)) with J the quarter turn, so that the robots neither meet nor spread (the
// collision monitor's work stays the same all run). Registered as bench_rotation, the name
// bench/bench_cli_law.py's Python file registers the same law under; bench_idle (zero controls)
// is the C++ side of the bare boundary.
#include <swarmbox/controller.hpp>

namespace {

struct Rotation : swarmbox::Controller {
  explicit Rotation(const swarmbox::ControllerParams& p) : k(p.number("gain", 1.0)) {}
  void compute(const swarmbox::World&, const swarmbox::State& s, swarmbox::Controls& u) override {
    const std::size_t n = s.size();
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < n; ++i) mx += s.x[i], my += s.y[i];
    mx /= static_cast<double>(n), my /= static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) u.set(i, {-k * (s.y[i] - my), k * (s.x[i] - mx)});
  }
  double k;
};

struct Idle : swarmbox::Controller {
  explicit Idle(const swarmbox::ControllerParams& p) { p.number("gain", 1.0); }
  void compute(const swarmbox::World&, const swarmbox::State&, swarmbox::Controls&) override {}
};

const bool registered = (swarmbox::register_controller<Rotation>("bench_rotation"),
                         swarmbox::register_controller<Idle>("bench_idle"), true);

}  // namespace
