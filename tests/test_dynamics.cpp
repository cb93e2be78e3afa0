// Each model's Euler step against values computed by hand.
#include <doctest/doctest.h>

#include <cmath>

#include "swarmbox/sim/dynamics.hpp"

using namespace swarmbox;

namespace {

State one_robot(double x, double y) {
  State s(1);
  s.x[0] = x;
  s.y[0] = y;
  return s;
}

Controls control(double a, double b) {
  return Controls{{a}, {b}};
}

}  // namespace

TEST_CASE("single integrator: p(k+1) = p + dt u") {
  State s = one_robot(2.0, 1.0);
  const Controls u = control(3.0, -4.0);
  apply_commanded_velocity(Model::single_integrator, 0, u, s);
  CHECK(s.speed[0] == doctest::Approx(5.0));
  CHECK(s.heading[0] == doctest::Approx(std::atan2(-4.0, 3.0)));
  euler_step(Model::single_integrator, 0.1, 0, u, s);
  CHECK(s.x[0] == doctest::Approx(2.3));
  CHECK(s.y[0] == doctest::Approx(0.6));
}

TEST_CASE("unicycle Euler step advances x y v and θ from their values at step k") {
  State s = one_robot(2.0, 1.0);
  s.speed[0] = 1.0;
  s.heading[0] = M_PI / 4;
  s.vx[0] = std::cos(M_PI / 4);
  s.vy[0] = std::sin(M_PI / 4);
  euler_step(Model::unicycle, 0.01, 0, control(0.5, -2.0), s);
  CHECK(s.x[0] == doctest::Approx(2.0 + 0.01 * std::sqrt(0.5)));
  CHECK(s.y[0] == doctest::Approx(1.0 + 0.01 * std::sqrt(0.5)));
  CHECK(s.speed[0] == doctest::Approx(1.005));
  CHECK(s.heading[0] == doctest::Approx(M_PI / 4 - 0.02));
  // the velocity fields follow the new v and θ
  CHECK(s.vx[0] == doctest::Approx(1.005 * std::cos(M_PI / 4 - 0.02)));
  CHECK(s.vy[0] == doctest::Approx(1.005 * std::sin(M_PI / 4 - 0.02)));
}

TEST_CASE("double integrator Euler step moves with v(k) and then updates v") {
  State s = one_robot(0.0, 0.0);
  set_velocity(0, {1.0, 2.0}, s);
  euler_step(Model::double_integrator, 0.5, 0, control(-2.0, 0.0), s);
  CHECK(s.x[0] == doctest::Approx(0.5));
  CHECK(s.y[0] == doctest::Approx(1.0));
  CHECK(s.vx[0] == doctest::Approx(0.0));
  CHECK(s.vy[0] == doctest::Approx(2.0));
  CHECK(s.heading[0] == doctest::Approx(M_PI / 2));
}

TEST_CASE("an integrator at rest keeps its last heading") {
  State s = one_robot(0.0, 0.0);
  set_velocity(0, {0.0, 1.0}, s);
  set_velocity(0, {0.0, 0.0}, s);
  CHECK(s.heading[0] == doctest::Approx(M_PI / 2));
  CHECK(s.speed[0] == 0.0);
}
