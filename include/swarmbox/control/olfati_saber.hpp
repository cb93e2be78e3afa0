#pragma once
// Olfati-Saber's flocking (IEEE TAC 51(3), 2006, "Flocking for multi-agent dynamic systems:
// algorithms and theory"), in the paper's notation — q position, p velocity:
//   u_i = Σ_{j: ‖q_j − q_i‖ < r} [c1α φ_α(‖q_j − q_i‖_σ) σ_ε(q_j − q_i) + c2α ρ_hα(‖q_j − q_i‖_σ / r_α)(p_j − p_i)]
//       + Σ_{k: ‖q̂_k − q_i‖ < r'} [c1β φ_β(‖q̂_k − q_i‖_σ) σ_ε(q̂_k − q_i) + c2β ρ_hβ(‖q̂_k − q_i‖_σ / d_β)(p̂_k − p_i)]
//       − c1γ (q_i − q_r) − c2γ (p_i − p_r)
// with the σ-norm ‖z‖_σ = (√(1 + ε‖z‖²) − 1)/ε, its gradient σ_ε(z) = z/√(1 + ε‖z‖²), the bump ρ_h,
// φ(s) = ½[(a + b) σ₁(s + c) + (a − b)], φ_α(s) = ρ_hα(s/r_α) φ(s − d_α),
// φ_β(s) = ρ_hβ(s/d_β)(σ₁(s − d_β) − 1), and the β-agent of each obstacle (its projection).
#include <optional>
#include <vector>

#include "swarmbox/sim/network.hpp"
#include "swarmbox/sim/obstacle_grid.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// ‖z‖_σ for ‖z‖ = length: (√(1 + ε length²) − 1)/ε.
double sigma_norm(double length, double epsilon);
/// σ_ε(z) = z/√(1 + ε‖z‖²), the gradient of ‖z‖_σ.
Vec2 sigma_gradient(Vec2 z, double epsilon);
/// σ₁(s) = s/√(1 + s²).
double sigma_1(double s);
/// ρ_h(s): 1 on [0, h), ½(1 + cos(π(s − h)/(1 − h))) on [h, 1], 0 beyond.
double bump(double s, double h);

/// The law's constants, from its spec: r_α = ‖r‖_σ, d_α = ‖d‖_σ, d_β = ‖d′‖_σ, c = |a − b|/√(4ab).
/// The β-agent of an obstacle for a robot at q moving at p: μ = R/‖q − y‖, a = (q − y)/‖q − y‖,
/// q̂ = μ q + (1 − μ) y (the nearest point of the perimeter), p̂ = μ (I − a aᵀ) p (tangent).
struct BetaAgent {
  Vec2 position, velocity;
};

struct OlfatiSaberConstants {
  explicit OlfatiSaberConstants(const OlfatiSaberSpec& spec);
  OlfatiSaberSpec spec;
  double r_alpha, d_alpha, d_beta, c;
  double phi(double s) const;        ///< φ(s)
  double phi_alpha(double s) const;  ///< φ_α(s), the derivative of the pair potential ψ_α
  double phi_beta(double s) const;   ///< φ_β(s), the derivative of the obstacle potential ψ_β
  /// The α-term on robot i from robot j, z = q_j − q_i, w = p_j − p_i.
  Vec2 alpha_term(Vec2 z, Vec2 w) const;
  /// The β-term on a robot at q with velocity p from one obstacle (zero beyond r′).
  Vec2 beta_term(const Obstacle& obstacle, Vec2 q, Vec2 p) const;
  /// The β-term from a wall: its β-agent at the wall's point closest to q, moving at P p (the
  /// velocity's part along the wall, P = I − a aᵀ, a the unit normal towards q).
  Vec2 beta_term(const WallSegment& wall, Vec2 q, Vec2 p) const;

 private:
  Vec2 beta_from(const BetaAgent& beta, Vec2 q, Vec2 p) const;
};

BetaAgent beta_agent(const Obstacle& obstacle, Vec2 q, Vec2 p);

/// The γ-term's reference (q_r, p_r) at time t: the goal at rest, or the point going round the
/// circle reference, R (cos ωt, sin ωt) at Rω (−sin ωt, cos ωt); none without either.
struct GroupReference {
  Vec2 position, velocity;
};
std::optional<GroupReference> group_reference(const FlockingSpec& spec, double t);

/// Fills u(k) for every robot. `near`: the obstacles within r′ (null: test every obstacle).
void olfati_saber_controls(const FlockingSpec& spec, const OlfatiSaberConstants& constants,
                           const std::vector<Obstacle>& obstacles, const ObstacleGrid* near, const State& state,
                           const Network& network, Controls& u);

}  // namespace swarmbox
