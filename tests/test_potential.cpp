// Every potential's gradient against central finite differences, and d against its formula.
#include <doctest/doctest.h>

#include <cmath>

#include "swarmbox/control/potential.hpp"

using namespace swarmbox;

namespace {

// ∇f by central differences
template <class F>
Vec2 numeric_gradient(F f, Vec2 p, double h = 1e-6) {
  return {(f(p + Vec2{h, 0}) - f(p - Vec2{h, 0})) / (2 * h), (f(p + Vec2{0, h}) - f(p - Vec2{0, h})) / (2 * h)};
}

void check_close(Vec2 analytic, Vec2 numeric, double rel = 1e-6) {
  const double scale = std::max(1.0, norm(numeric));
  CHECK(analytic.x == doctest::Approx(numeric.x).epsilon(rel).scale(scale));
  CHECK(analytic.y == doctest::Approx(numeric.y).epsilon(rel).scale(scale));
}

const Vec2 kSamples[] = {{2, 1}, {3.3, 4.7}, {5.5, 6.2}, {7.1, 2.2}, {4.6, 4.1}, {0.3, -1.2}};

}  // namespace

TEST_CASE("d is the vector from the nearest perimeter point to the robot") {
  const Obstacle point{{4, 4}, 0.0}, circle{{5, 5}, 0.2};
  const Vec2 d0 = obstacle_offset({6, 7}, point);
  CHECK(d0.x == doctest::Approx(2.0));
  CHECK(d0.y == doctest::Approx(3.0));
  // d = (p − c)(1 − R/‖p − c‖): length ‖p − c‖ − R, same direction as p − c
  const Vec2 p{6, 5.5};
  const Vec2 d = obstacle_offset(p, circle);
  const double r = std::hypot(1.0, 0.5);
  CHECK(norm(d) == doctest::Approx(r - 0.2));
  CHECK(d.x == doctest::Approx(1.0 * (1 - 0.2 / r)));
  CHECK(d.y == doctest::Approx(0.5 * (1 - 0.2 / r)));
  // the nearest perimeter point lies on the circle
  const Vec2 q = p - d;
  CHECK(norm(q - circle.center) == doctest::Approx(0.2));
}

TEST_CASE("attractive gradients match finite differences") {
  for (AttractiveKind kind : {AttractiveKind::quadratic, AttractiveKind::conic}) {
    PotentialFieldSpec spec;
    spec.goal = {6, 6};
    spec.alpha = 1.7;
    spec.attractive = kind;
    for (Vec2 p : kSamples)
      check_close(attractive_gradient(spec, p),
                  numeric_gradient([&](Vec2 q) { return attractive_potential(spec, q); }, p));
  }
}

TEST_CASE("repulsive gradients match finite differences for point and circular obstacles") {
  const Obstacle obstacles[] = {{{4, 4}, 0.0}, {{5, 5}, 0.2}, {{6, 4}, 0.7}};
  std::vector<RepulsiveSpec> specs;
  for (double n : {1.0, 2.0, 0.5}) specs.push_back({RepulsiveKind::power, n, INFINITY});
  specs.push_back({RepulsiveKind::khatib, 1.0, 3.0});
  specs.push_back({RepulsiveKind::khatib, 1.0, INFINITY});
  for (const RepulsiveSpec& spec : specs)
    for (const Obstacle& o : obstacles)
      for (Vec2 p : kSamples) {
        if (norm(p - o.center) <= o.radius + 0.05) continue;
        const double r = norm(obstacle_offset(p, o));
        if (spec.kind == RepulsiveKind::khatib && std::abs(r - spec.influence) < 1e-3) continue;  // the kink
        auto u = [&](Vec2 q) { return repulsive_potential(spec, 2.5, obstacle_offset(q, o)); };
        check_close(repulsive_gradient(spec, 2.5, obstacle_offset(p, o)), numeric_gradient(u, p, 1e-7), 1e-5);
      }
}

TEST_CASE("khatib repulsion vanishes beyond its influence distance") {
  const RepulsiveSpec spec{RepulsiveKind::khatib, 1.0, 1.5};
  CHECK(repulsive_potential(spec, 1.0, {2.0, 0.0}) == 0.0);
  CHECK(norm(repulsive_gradient(spec, 1.0, {2.0, 0.0})) == 0.0);
  CHECK(repulsive_potential(spec, 1.0, {1.0, 0.0}) == doctest::Approx(0.5 * std::pow(1.0 - 1.0 / 1.5, 2)));
}

TEST_CASE("the whole field's gradient sums every obstacle and matches finite differences") {
  PotentialFieldSpec spec;
  spec.goal = {6, 6};
  spec.beta = 3.0;
  const std::vector<Obstacle> obstacles{{{4, 4}, 0.2}, {{6, 4}, 0.2}, {{2, 5}, 0.0}};
  for (Vec2 p : kSamples) {
    auto u = [&](Vec2 q) { return potential(spec, obstacles, q); };
    check_close(potential_gradient(spec, obstacles, p), numeric_gradient(u, p, 1e-7), 1e-5);
  }
  // with β = 0 only the attraction is left, even on an obstacle's centre
  spec.beta = 0.0;
  const Vec2 g = potential_gradient(spec, obstacles, {4, 4});
  CHECK(g.x == doctest::Approx(-2.0));
  CHECK(g.y == doctest::Approx(-2.0));
}
