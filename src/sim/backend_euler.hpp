#pragma once
// physics: euler — the lab's discretization in double precision.
#include "swarmbox/sim/backend.hpp"

namespace swarmbox {

class EulerBackend final : public Backend {
 public:
  explicit EulerBackend(const World& world);
  void step(const Controls& u, State& state) override;

 private:
  const World& world_;
  bool double_integrators_ = false;  // every robot is one: the step is one loop over arrays
};

}  // namespace swarmbox
