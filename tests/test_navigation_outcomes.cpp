// Lab outcomes: every navigation world ends at rest at a minimum of U, checked against an independent
// solution of ∇U = 0 (Newton's method from the goal), not against numbers copied from a run.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>

#include "support.hpp"
#include "swarmbox/control/potential.hpp"
#include "swarmbox/outputs/summary_json.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

// Solves ∇U(p) = 0 by Newton's method with a finite-difference Hessian and step halving, from p0.
Vec2 solve_stationary_point(const World& world, Vec2 p0) {
  const auto& spec = std::get<PotentialFieldSpec>(world.controller);
  auto grad = [&](Vec2 p) {
    const Vec2 g = potential_gradient(spec, world.obstacles, p);
    return Eigen::Vector2d(g.x, g.y);
  };
  Eigen::Vector2d p(p0.x, p0.y);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const Eigen::Vector2d g = grad({p.x(), p.y()});
    if (g.norm() < 1e-13) break;
    Eigen::Matrix2d H;
    const double h = 1e-6;
    for (int c = 0; c < 2; ++c) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e[c] = h;
      H.col(c) = (grad({p.x() + e.x(), p.y() + e.y()}) - grad({p.x() - e.x(), p.y() - e.y()})) / (2 * h);
    }
    const Eigen::Vector2d step = H.colPivHouseholderQr().solve(-g);
    double t = 1.0;
    while (t > 1e-6 && grad({p.x() + t * step.x(), p.y() + t * step.y()}).norm() >= g.norm()) t /= 2;
    p += t * step;
  }
  return {p.x(), p.y()};
}

// On the line through a single obstacle and the goal, ∇U = 0 reads α(r − L) = β/(r − R)²
// (power repulsion, n = 1), r the distance from the obstacle's centre: solved by bisection.
double collinear_offset_from_goal(double alpha, double beta, double L, double R) {
  double lo = L, hi = L + 10.0;
  for (int i = 0; i < 200; ++i) {
    const double r = 0.5 * (lo + hi);
    (alpha * (r - L) - beta / ((r - R) * (r - R)) < 0 ? lo : hi) = r;
  }
  return 0.5 * (lo + hi) - L;
}

struct NavigationExpectation {
  std::string file;
  double approx_distance;  // the rounded figure, as a sanity bound
  double tolerance;
};

}  // namespace

TEST_CASE("the collinear lab worlds' minima lie where the one-dimensional balance puts them") {
  CHECK(collinear_offset_from_goal(1, 1, std::sqrt(8.0), 0.0) == doctest::Approx(0.115).epsilon(0.01));
  CHECK(collinear_offset_from_goal(1, 1, std::sqrt(2.0), 0.2) == doctest::Approx(0.39).epsilon(0.01));
  CHECK(collinear_offset_from_goal(1, 20, std::sqrt(2.0), 0.0) > 1.5);
  // Newton's method in the plane finds the same points
  const World w = lab_world("unicycle_strong_repulsion.yaml");
  const Vec2 p = solve_stationary_point(w, {6, 6});
  CHECK(norm(p - Vec2{6, 6}) == doctest::Approx(collinear_offset_from_goal(1, 20, std::sqrt(2.0), 0.0)).epsilon(1e-9));
}

TEST_CASE("every navigation world ends at rest at the minimum of U found independently") {
  const std::vector<NavigationExpectation> worlds = {
      {"single_integrator_point_obstacle.yaml", 0.115, 0.002},
      {"unicycle_point_obstacle.yaml", 0.115, 0.002},
      {"unicycle_point_obstacle_backwards.yaml", 0.115, 0.002},
      {"unicycle_circular_obstacle.yaml", 0.39, 0.005},
      {"unicycle_two_obstacles.yaml", -1.0, 0.0},  // no figure given: only the independent solution
      {"unicycle_strong_repulsion.yaml", -1.0, 0.0},
  };
  for (const NavigationExpectation& e : worlds) {
    for (const char* physics : {"euler", "box2d"}) {
      CAPTURE(e.file);
      CAPTURE(physics);
      const World world = lab_world(e.file, {parse_override(std::string("physics=") + physics)});
      const auto& spec = std::get<PotentialFieldSpec>(world.controller);
      const Vec2 minimum = solve_stationary_point(world, spec.goal);
      const RunResult r = simulate(world);
      REQUIRE(r.navigation.has_value());
      const RobotNavigation& nav = r.navigation->robots[0];
      const bool euler = std::string(physics) == "euler";
      CHECK(nav.final_gradient_norm < (euler ? 1e-6 : 1e-4));
      CHECK(nav.at_equilibrium);
      REQUIRE(nav.rest_point.has_value());
      CHECK(std::string(nav.rest_point->kind) == "minimum");
      CHECK(norm(r.final.position(0) - minimum) < (euler ? 1e-6 : 1e-4));
      CHECK(nav.final_distance == doctest::Approx(norm(minimum - spec.goal)).epsilon(euler ? 1e-6 : 1e-3));
      if (e.approx_distance > 0) CHECK(std::abs(nav.final_distance - e.approx_distance) < e.tolerance);
    }
  }
}

TEST_CASE("strong repulsion: the goal is not reached and the summary says where the robot stopped") {
  const World world = lab_world("unicycle_strong_repulsion.yaml");
  const RunResult r = simulate(world);
  const Json summary = summary_json(world, r);
  const Json& goal = summary["goal"];
  CHECK(goal["reached"] == false);
  CHECK(goal["final_distance"].get<double>() > 1.5);
  CHECK(goal["at_equilibrium"] == true);
  REQUIRE(goal["stalled_away_from_goal"].size() == 1);
  CHECK(goal["stalled_away_from_goal"][0]["kind"] == "minimum");
  CHECK(goal["verdicts"][0].get<std::string>().find("did NOT reach the goal") != std::string::npos);
  const Vec2 minimum = solve_stationary_point(world, {6, 6});
  CHECK(goal["stalled_away_from_goal"][0]["position"][0].get<double>() == doctest::Approx(minimum.x).epsilon(1e-4));
}

TEST_CASE("the lab worlds that end within tolerance report the goal reached and when") {
  const World world = lab_world("single_integrator_point_obstacle.yaml");
  const RunResult r = simulate(world);
  const RobotNavigation& nav = r.navigation->robots[0];
  CHECK(nav.reached);
  REQUIRE(nav.time_reached.has_value());
  CHECK(*nav.time_reached > 0.0);
  CHECK(*nav.time_reached < world.time.duration);
}
