// Olfati-Saber's flocking against its theory: each term is minus the gradient of its potential,
// the β-agent is the projection the paper defines, a small flock settles into an α-lattice, the
// α-term conserves the mean velocity, and the paper's three set-ups do what they show.
#include <doctest/doctest.h>

#include <random>

#include "support.hpp"
#include "swarmbox/control/olfati_saber.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

// ∫_{from}^{to} f by composite Simpson
template <class F>
double integral(F f, double from, double to, int intervals = 4000) {
  const double h = (to - from) / intervals;
  double sum = f(from) + f(to);
  for (int k = 1; k < intervals; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(from + k * h);
  return sum * h / 3.0;
}

// −∇V(q) by central differences
template <class V>
Vec2 minus_gradient(V v, Vec2 q, double h = 1e-5) {
  return {-(v(q + Vec2{h, 0}) - v(q - Vec2{h, 0})) / (2 * h), -(v(q + Vec2{0, h}) - v(q - Vec2{0, h})) / (2 * h)};
}

OlfatiSaberSpec gradient_only() {
  OlfatiSaberSpec spec;  // the paper's defaults, gradient gains 1, consensus gains 0
  spec.c1_alpha = spec.c1_beta = 1.0;
  spec.c2_alpha = spec.c2_beta = 0.0;
  return spec;
}

const std::string kThree = R"(name: three agents
time: {dt: 0.01, duration: 60}
physics: euler
robots:
  - {model: double_integrator, radius: 0, position: [[0, 0], [6.8, 0], [3.2, 6.2]], velocity: [[0.05, 0], [0, 0.05], [-0.05, 0]]}
network: {type: radius, rho: 8.4}
controller: {type: flocking, law: olfati_saber}
)";

}  // namespace

TEST_CASE("the sigma-gradient is the gradient of the sigma-norm and the bump is continuous") {
  const double eps = 0.1;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int k = 0; k < 200; ++k) {
    const Vec2 z{u(rng), u(rng)};
    const Vec2 numeric = -1.0 * minus_gradient([&](Vec2 q) { return sigma_norm(norm(q), eps); }, z);
    CHECK(norm(numeric - sigma_gradient(z, eps)) < 1e-8);
  }
  for (const double h : {0.2, 0.9}) {
    CHECK(bump(h - 1e-12, h) == doctest::Approx(bump(h + 1e-12, h)));
    CHECK(bump(1.0, h) == doctest::Approx(0.0));
    CHECK(bump(0.5 * h, h) == 1.0);
    CHECK(bump(1.0001, h) == 0.0);
  }
}

TEST_CASE("the alpha-term is minus the gradient of the pair potential psi_alpha") {
  const OlfatiSaberConstants k(gradient_only());
  // ψ_α(s) = ∫_{d_α}^{s} φ_α
  auto psi = [&](double s) { return integral([&](double x) { return k.phi_alpha(x); }, k.d_alpha, s); };
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586), length(0.5, 8.3);
  for (int n = 0; n < 60; ++n) {
    const double a = angle(rng), l = length(rng);
    const Vec2 qj{l * std::cos(a), l * std::sin(a)}, qi{0, 0};
    const Vec2 numeric = minus_gradient([&](Vec2 q) { return psi(sigma_norm(norm(qj - q), k.spec.epsilon)); }, qi);
    const Vec2 term = k.alpha_term(qj - qi, {});
    CHECK(norm(term - numeric) < 1e-6 * std::max(1.0, norm(term)));
  }
  // attractive beyond d, repulsive inside, nothing beyond r
  CHECK(k.alpha_term({7.5, 0}, {}).x > 0.0);
  CHECK(k.alpha_term({6.5, 0}, {}).x < 0.0);
  CHECK(k.alpha_term({8.5, 0}, {}).x == 0.0);
}

TEST_CASE("the beta-term is minus the gradient of the obstacle potential psi_beta") {
  const OlfatiSaberConstants k(gradient_only());
  auto psi = [&](double s) { return integral([&](double x) { return k.phi_beta(x); }, k.d_beta, s); };
  const Obstacle o{{3.0, -2.0}, 2.5};
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586), gap(0.3, 5.0);
  for (int n = 0; n < 60; ++n) {
    const double a = angle(rng), g = gap(rng);
    const Vec2 q = o.center + (o.radius + g) * Vec2{std::cos(a), std::sin(a)};
    // V(q) = ψ_β(‖q̂(q) − q‖_σ): the β-agent moves with q
    const Vec2 numeric = minus_gradient(
        [&](Vec2 x) { return psi(sigma_norm(norm(beta_agent(o, x, {}).position - x), k.spec.epsilon)); }, q);
    const Vec2 term = k.beta_term(o, q, {});
    CHECK(norm(term - numeric) < 1e-6 * std::max(1.0, norm(term)));
    if (g < k.spec.d_obstacle * 0.9) CHECK(dot(term, q - o.center) > 0.0);  // pushes away from the obstacle
  }
}

TEST_CASE("the beta-agent is the nearest point of the perimeter, moving along it") {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-20.0, 20.0), radius(0.1, 6.0);
  for (int n = 0; n < 500; ++n) {
    const Obstacle o{{u(rng), u(rng)}, radius(rng)};
    Vec2 q{u(rng), u(rng)};
    if (norm(q - o.center) < o.radius + 0.01) continue;
    const Vec2 p{u(rng), u(rng)};
    const BetaAgent b = beta_agent(o, q, p);
    const Vec2 a = (1.0 / norm(q - o.center)) * (q - o.center);
    CHECK(std::abs(norm(b.position - o.center) - o.radius) < 1e-12 * std::max(1.0, o.radius));  // on the circle
    CHECK(std::abs(dot(b.velocity, a)) < 1e-12 * std::max(1.0, norm(p)));                       // tangent
    CHECK(std::abs(norm(b.position - q) - (norm(q - o.center) - o.radius)) < 1e-12 * norm(q - o.center));
  }
}

// The paper's action function repels far more strongly than it attracts (the bump damps the pull
// beyond d), so a pair released much closer than d flies apart past r: start near the lattice.
TEST_CASE("three agents settle into an alpha-lattice with every pair d apart") {
  const RunResult r = simulate(world_from_yaml(kThree));
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j)
      CHECK(norm(r.final.position(i) - r.final.position(j)) == doctest::Approx(7.0).epsilon(1e-3 / 7));
  REQUIRE(r.flocking->lattice);
  CHECK(r.flocking->lattice->final.edges == 3);
  CHECK(r.flocking->lattice->final.deviation_energy < 1e-6);
}

TEST_CASE("free flocking with only the alpha-term keeps the mean velocity constant") {
  const RunResult r =
      simulate(lab_world("flocking_olfati_saber_free.yaml", {{"physics", "euler"}, {"time.duration", "10"}}));
  REQUIRE(r.flocking->predicted_velocity);  // symmetric and nothing from outside the flock
  CHECK(r.flocking->velocity_error < 1e-9);
}

TEST_CASE("Algorithm 1: from random positions the flock forms alpha-lattices at distance d") {
  const RunResult r = simulate(lab_world("flocking_olfati_saber_free.yaml"));
  const LatticeOutcome& l = *r.flocking->lattice;
  CHECK(l.final.deviation_energy < l.initial.deviation_energy / 100);
  CHECK(std::abs(l.final.mean_neighbor_distance - 7.0) < 0.05 * 7.0);
  CHECK(l.final.edges > 100);
}

TEST_CASE("Algorithm 2: with a goal the flock stays one connected lattice and arrives") {
  const RunResult r = simulate(lab_world("flocking_olfati_saber_goal.yaml"));
  const LatticeOutcome& l = *r.flocking->lattice;
  CHECK(l.final.relative_connectivity == 1.0);
  CHECK(r.flocking->final_components == 1);
  CHECK(*r.flocking->goal_distance < 2.0);
  CHECK(std::abs(l.final.mean_neighbor_distance - 7.0) < 0.05 * 7.0);
}

TEST_CASE("Algorithm 3: the flock squeezes between the obstacles without touching one and re-joins") {
  for (const char* physics : {"box2d", "euler"}) {
    CAPTURE(physics);
    const RunResult r = simulate(lab_world("flocking_olfati_saber_obstacles.yaml", {{"physics", physics}}));
    CHECK(r.collisions.robot_obstacle == 0);
    CHECK(r.collisions.closest_robot_obstacle.clearance > 0.0);
    CHECK(r.flocking->max_components > 1);  // the obstacles split it
    CHECK(r.flocking->final_components == 1);
    CHECK(r.flocking->lattice->final.relative_connectivity == 1.0);
    CHECK(*r.flocking->goal_distance < 2.0);
  }
}

TEST_CASE("Olfati-Saber's keys are checked: the other law's keys, a network shorter than r, a > b") {
  const std::string base =
      "name: o\ntime: {dt: 0.01, duration: 1}\nrobots:\n"
      "  - {model: double_integrator, position: [0, 0]}\n";
  auto error = [&](const std::string& rest) {
    try {
      world_from_yaml(base + rest, "o.yaml");
    } catch (const WorldError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  CHECK(error("network: {type: radius, rho: 9}\ncontroller: {type: flocking, law: olfati_saber, gamma: 1}\n")
            .find("controller.gamma: a key of Reynolds' law") != std::string::npos);
  CHECK(error("network: {type: radius, rho: 5}\ncontroller: {type: flocking, law: olfati_saber}\n")
            .find("network.rho: must be ≥ controller.r = 8.4") != std::string::npos);
  CHECK(error("network: {type: radius, rho: 9}\ncontroller: {type: flocking, law: olfati_saber, a: 6}\n")
            .find("controller.a: must be ≤ b") != std::string::npos);
  CHECK(error("network: {type: radius, rho: 9}\ncontroller: {type: flocking, d: 5}\n").find("say law: olfati_saber") !=
        std::string::npos);
  CHECK(
      error("network: {type: radius, rho: 9}\ncontroller: {type: flocking, law: olfati_saber, goal: {position: [1, 1], "
            "gain: 2}}\n")
          .find("c1_gamma") != std::string::npos);
}
