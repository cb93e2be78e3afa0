#pragma once
// physics: euler — the lab's discretization in double precision.
#include "swarmbox/sim/backend.hpp"

namespace swarmbox {

class EulerBackend final : public Backend {
 public:
  explicit EulerBackend(const World& world) : world_(world) {}
  void step(const Controls& u, State& state) override;

 private:
  const World& world_;
};

}  // namespace swarmbox
