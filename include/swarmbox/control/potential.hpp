#pragma once
// Artificial potentials for navigation: an attractive bowl at the goal plus one repulsive term per
// obstacle. Every function of p has its analytic gradient beside it (checked against finite
// differences in tests/test_potential.cpp).
#include <cmath>
#include <vector>

#include "swarmbox/vec2.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// d: from the nearest point of the obstacle's perimeter to p, d = (p − c)(1 − R/‖p − c‖).
/// For a point obstacle (R = 0) it is p − c. ‖d‖ is the distance from p to the perimeter.
Vec2 obstacle_offset(Vec2 p, const Obstacle& obstacle);

/// U_att(p) and ∇U_att(p).
double attractive_potential(const PotentialFieldSpec& spec, Vec2 p);
Vec2 attractive_gradient(const PotentialFieldSpec& spec, Vec2 p);

/// U_rep as a function of d, and its gradient with respect to p. Because U_rep depends on ‖d‖ only
/// and ∇_p ‖d‖ = d/‖d‖, the gradient is U_rep'(‖d‖) · d/‖d‖.
double repulsive_potential(const RepulsiveSpec& spec, double beta, Vec2 d);
inline Vec2 repulsive_gradient(const RepulsiveSpec& spec, double beta, Vec2 d);

/// rᵉ, multiplied out for the small whole exponents of the lab's potentials (std::pow is slow).
inline double power_of(double r, double e) {
  if (e == 1.0) return r;
  if (e == 2.0) return r * r;
  if (e == 3.0) return r * r * r;
  if (e == 4.0) return (r * r) * (r * r);
  return std::pow(r, e);
}

// Inline: it runs once per neighbour pair per step, in the innermost loops.
inline Vec2 repulsive_gradient(const RepulsiveSpec& spec, double beta, Vec2 d) {
  const double r = norm(d);
  switch (spec.kind) {
    case RepulsiveKind::power:
      // ∇U = −β d / ‖d‖ⁿ⁺²
      return (-beta / power_of(r, spec.n + 2.0)) * d;
    case RepulsiveKind::khatib: {
      // ∇U = −β (1/‖d‖ − 1/ρ₀) d / ‖d‖³
      if (r >= spec.influence) return {};
      const double w = 1.0 / r - 1.0 / spec.influence;
      return (-beta * w / (r * r * r)) * d;
    }
  }
  return {};
}

/// The whole field: U = U_att + Σ_obstacles U_rep, and ∇U.
double potential(const PotentialFieldSpec& spec, const std::vector<Obstacle>& obstacles, Vec2 p);
Vec2 potential_gradient(const PotentialFieldSpec& spec, const std::vector<Obstacle>& obstacles, Vec2 p);

}  // namespace swarmbox
