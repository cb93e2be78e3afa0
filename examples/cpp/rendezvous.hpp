#pragma once
// Rendezvous with collision avoidance, for single integrators: each robot moves towards the robots
// it hears (within ρ) and away from those closer than a safety distance,
//   u_i = k Σ_{j: ‖p_j − p_i‖ < ρ} (p_j − p_i) + c Σ_{j: s_ij < d} (1/s_ij − 1/d) (p_i − p_j)/‖p_i − p_j‖,
// s_ij the surface-to-surface clearance, with ‖u_i‖ saturated at vmax.
#include <swarmbox/swarmbox.hpp>

class Rendezvous : public swarmbox::Controller {
 public:
  /// Keys: gain k, rho ρ [m], avoid c, safety d [m], vmax [m/s].
  explicit Rendezvous(const swarmbox::ControllerParams& params);
  void compute(const swarmbox::World& world, const swarmbox::State& state, swarmbox::Controls& u) override;

 private:
  double gain_, rho_, avoid_, safety_, vmax_;
};

/// Makes `controller: {type: rendezvous, ...}` loadable.
void register_rendezvous();
