#include "swarmbox/control/olfati_saber.hpp"

#include <cmath>
#include <numbers>

#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {

double sigma_norm(double length, double epsilon) {
  // (√(1 + ε‖z‖²) − 1)/ε
  return (std::sqrt(1.0 + epsilon * length * length) - 1.0) / epsilon;
}

Vec2 sigma_gradient(Vec2 z, double epsilon) {
  // z/√(1 + ε‖z‖²)
  return (1.0 / std::sqrt(1.0 + epsilon * squared_norm(z))) * z;
}

double sigma_1(double s) {
  return s / std::sqrt(1.0 + s * s);
}

double bump(double s, double h) {
  if (s < 0.0) return 0.0;
  if (s < h) return 1.0;
  if (s <= 1.0) return 0.5 * (1.0 + std::cos(std::numbers::pi * (s - h) / (1.0 - h)));
  return 0.0;
}

OlfatiSaberConstants::OlfatiSaberConstants(const OlfatiSaberSpec& s)
    : spec(s),
      r_alpha(sigma_norm(s.r, s.epsilon)),
      d_alpha(sigma_norm(s.d, s.epsilon)),
      d_beta(sigma_norm(s.d_obstacle, s.epsilon)),
      c(std::abs(s.a - s.b) / std::sqrt(4.0 * s.a * s.b)) {}

double OlfatiSaberConstants::phi(double s) const {
  // ½[(a + b) σ₁(s + c) + (a − b)]
  return 0.5 * ((spec.a + spec.b) * sigma_1(s + c) + (spec.a - spec.b));
}

double OlfatiSaberConstants::phi_alpha(double s) const {
  // ρ_hα(s/r_α) φ(s − d_α)
  return bump(s / r_alpha, spec.h_alpha) * phi(s - d_alpha);
}

double OlfatiSaberConstants::phi_beta(double s) const {
  // ρ_hβ(s/d_β)(σ₁(s − d_β) − 1)
  return bump(s / d_beta, spec.h_beta) * (sigma_1(s - d_beta) - 1.0);
}

Vec2 OlfatiSaberConstants::alpha_term(Vec2 z, Vec2 w) const {
  // c1α φ_α(‖z‖_σ) σ_ε(z) + c2α ρ_hα(‖z‖_σ/r_α) w, with √(1 + ε‖z‖²) computed once for both
  const double root = std::sqrt(1.0 + spec.epsilon * squared_norm(z));
  const double s = (root - 1.0) / spec.epsilon;
  const double a_ij = bump(s / r_alpha, spec.h_alpha);
  return (spec.c1_alpha * a_ij * phi(s - d_alpha) / root) * z + (spec.c2_alpha * a_ij) * w;
}

BetaAgent beta_agent(const Obstacle& o, Vec2 q, Vec2 p) {
  const Vec2 from = q - o.center;
  const double distance = norm(from);
  const double mu = o.radius / distance;
  const Vec2 a = (1.0 / distance) * from;
  // q̂ = μ q + (1 − μ) y;  p̂ = μ P p, P = I − a aᵀ
  return {mu * q + (1.0 - mu) * o.center, mu * (p - dot(a, p) * a)};
}

Vec2 OlfatiSaberConstants::beta_term(const Obstacle& o, Vec2 q, Vec2 p) const {
  // ‖q̂ − q‖ is the distance to the perimeter: the β-agent acts within r′
  if (norm(q - o.center) - o.radius >= spec.r_obstacle) return {};
  return beta_from(beta_agent(o, q, p), q, p);
}

Vec2 OlfatiSaberConstants::beta_term(const WallSegment& wall, Vec2 q, Vec2 p) const {
  const Vec2 nearest = wall.closest_point(q);
  const double distance = norm(q - nearest);
  if (distance >= spec.r_obstacle || distance == 0.0) return {};
  const Vec2 a = (1.0 / distance) * (q - nearest);
  return beta_from({nearest, p - dot(a, p) * a}, q, p);
}

Vec2 OlfatiSaberConstants::beta_from(const BetaAgent& beta, Vec2 q, Vec2 p) const {
  const Vec2 z = beta.position - q;
  const double root = std::sqrt(1.0 + spec.epsilon * squared_norm(z));
  const double s = (root - 1.0) / spec.epsilon;
  // c1β φ_β(‖z‖_σ) σ_ε(z) + c2β ρ_hβ(‖z‖_σ/d_β)(p̂ − p)
  return (spec.c1_beta * phi_beta(s) / root) * z + (spec.c2_beta * bump(s / d_beta, spec.h_beta)) * (beta.velocity - p);
}

std::optional<GroupReference> group_reference(const FlockingSpec& spec, double t) {
  if (spec.goal) return GroupReference{spec.goal->position, {}};
  if (spec.reference) {
    const CircleReference& c = *spec.reference;
    const double angle = c.omega * t;
    return GroupReference{{c.radius * std::cos(angle), c.radius * std::sin(angle)},
                          {-c.radius * c.omega * std::sin(angle), c.radius * c.omega * std::cos(angle)}};
  }
  return std::nullopt;
}

void olfati_saber_controls(const FlockingSpec& spec, const OlfatiSaberConstants& k,
                           const std::vector<Obstacle>& obstacles, const ObstacleGrid* near, const State& s,
                           const Network& net, Controls& u) {
  const std::size_t n = s.size();
  const double r2 = spec.olfati.r * spec.olfati.r;
  const std::optional<GroupReference> ref = group_reference(spec, s.time);
  const OlfatiSaberSpec& o = spec.olfati;
  parallel_for(n, [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) {
      const Vec2 qi = s.position(i), pi = s.velocity(i);
      Vec2 ui;
      // α: the robots within r
      auto alpha = [&](std::size_t j) {
        const Vec2 z = s.position(j) - qi;
        if (squared_norm(z) < r2) ui += k.alpha_term(z, s.velocity(j) - pi);
      };
      if (net.complete()) {
        for (std::size_t j = 0; j < n; ++j)
          if (j != i) alpha(j);
      } else {
        const Neighbors& nb = net.neighbors();
        for (std::uint32_t e = nb.begin[i]; e < nb.begin[i + 1]; ++e) alpha(nb.index[e]);
      }
      // β: the obstacles within r′
      auto beta = [&](std::uint32_t j) { ui += k.beta_term(obstacles[j], qi, pi); };
      if (near)
        near->for_each_near(qi, beta);
      else
        for (std::uint32_t j = 0; j < obstacles.size(); ++j) beta(j);
      for (const WallSegment& w : spec.walls) ui += k.beta_term(w, qi, pi);
      // γ: −c1γ (q_i − q_r) − c2γ (p_i − p_r)
      if (ref) ui += -o.c1_gamma * (qi - ref->position) - o.c2_gamma * (pi - ref->velocity);
      u.ux[i] = ui.x;
      u.uy[i] = ui.y;
    }
  });
}

}  // namespace swarmbox
