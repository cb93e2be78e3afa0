#include "swarmbox/control/potential.hpp"

#include <cmath>

namespace swarmbox {

Vec2 obstacle_offset(Vec2 p, const Obstacle& obstacle) {
  const Vec2 r = p - obstacle.center;
  if (obstacle.radius == 0.0) return r;
  // d = (p − c)(1 − R/‖p − c‖)
  return (1.0 - obstacle.radius / norm(r)) * r;
}

double attractive_potential(const PotentialFieldSpec& spec, Vec2 p) {
  const Vec2 e = p - spec.goal;
  switch (spec.attractive) {
    case AttractiveKind::quadratic:
      // U = α/2 ‖p − g‖²
      return 0.5 * spec.alpha * squared_norm(e);
    case AttractiveKind::conic:
      // U = α ‖p − g‖
      return spec.alpha * norm(e);
  }
  return 0.0;
}

Vec2 attractive_gradient(const PotentialFieldSpec& spec, Vec2 p) {
  const Vec2 e = p - spec.goal;
  switch (spec.attractive) {
    case AttractiveKind::quadratic:
      // ∇U = α (p − g)
      return spec.alpha * e;
    case AttractiveKind::conic: {
      // ∇U = α (p − g)/‖p − g‖, taken as 0 at the goal itself
      const double r = norm(e);
      return r > 0.0 ? (spec.alpha / r) * e : Vec2{};
    }
  }
  return {};
}

double repulsive_potential(const RepulsiveSpec& spec, double beta, Vec2 d) {
  const double r = norm(d);
  switch (spec.kind) {
    case RepulsiveKind::power:
      // U = β / (n ‖d‖ⁿ)
      return beta / (spec.n * power_of(r, spec.n));
    case RepulsiveKind::khatib: {
      // U = β/2 (1/‖d‖ − 1/ρ₀)² inside the influence distance ρ₀, 0 outside
      if (r >= spec.influence) return 0.0;
      const double w = 1.0 / r - 1.0 / spec.influence;
      return 0.5 * beta * w * w;
    }
  }
  return 0.0;
}

double potential(const PotentialFieldSpec& spec, const std::vector<Obstacle>& obstacles, Vec2 p) {
  double u = attractive_potential(spec, p);
  // β = 0 switches repulsion off outright (0·∞ would be NaN on a perimeter)
  if (spec.beta == 0.0) return u;
  for (const Obstacle& o : obstacles) u += repulsive_potential(spec.repulsive, spec.beta, obstacle_offset(p, o));
  for (const WallSegment& w : spec.walls) u += repulsive_potential(spec.repulsive, spec.beta, p - w.closest_point(p));
  return u;
}

Vec2 potential_gradient(const PotentialFieldSpec& spec, const std::vector<Obstacle>& obstacles, Vec2 p) {
  Vec2 g = attractive_gradient(spec, p);
  if (spec.beta == 0.0) return g;
  for (const Obstacle& o : obstacles) g += repulsive_gradient(spec.repulsive, spec.beta, obstacle_offset(p, o));
  // a wall repels like a point obstacle at its point closest to p: d = p − c(p), ∂c/∂p ⟂ d
  for (const WallSegment& w : spec.walls) g += repulsive_gradient(spec.repulsive, spec.beta, p - w.closest_point(p));
  return g;
}

}  // namespace swarmbox
