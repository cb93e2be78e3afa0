// Numbers written as the lab writes them: pi and arithmetic in any number a world reads, with
// errors that point at the offending character.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "world_files/number_expression.hpp"
#include "support.hpp"
#include "swarmbox/world_files/world_loader.hpp"

using namespace swarmbox;
using swarmbox::testing::world_error_of;

namespace {

constexpr double kPi = std::numbers::pi;

double value_of(const std::string& text) {
  const NumberExpression e = evaluate_number_expression(text);
  INFO("text: " << text << ", problem: " << e.problem);
  REQUIRE(e.ok);
  return e.value;
}

const std::string kWorld = R"(name: arithmetic
time: {dt: 0.01, duration: 1}
robots:
  - model: unicycle
    position: [2, 1]
    heading: pi/4
controller: {type: potential_field, goal: [6, 6]}
)";

std::string with(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

}  // namespace

TEST_CASE("number expressions: pi, the four operations, precedence and parentheses") {
  CHECK(value_of("pi") == kPi);
  CHECK(value_of("pi/4") == kPi / 4);
  CHECK(value_of("2*pi") == 2 * kPi);
  CHECK(value_of("-3*pi/4") == doctest::Approx(-3 * kPi / 4).epsilon(1e-15));
  CHECK(value_of("1e-3*5") == doctest::Approx(5e-3).epsilon(1e-15));
  CHECK(value_of("(1+2)/3") == 1.0);
  CHECK(value_of("1 + 2 * 3") == 7.0);     // * before +
  CHECK(value_of("1 - 2 - 3") == -4.0);    // left to right
  CHECK(value_of("8 / 4 / 2") == 1.0);     // left to right
  CHECK(value_of("2 * (3 + 4)") == 14.0);  // parentheses first
  CHECK(value_of("-(1 - 3) * 2") == 4.0);  // unary minus of a group
  CHECK(value_of("1 - -2") == 3.0);
  CHECK(value_of(".5 + 2.") == 2.5);
  CHECK(value_of("1E2") == 100.0);
  CHECK(std::isinf(value_of("1/0")));  // read_finite refuses it
}

TEST_CASE("number expressions: an error names the offending character") {
  auto error = [](const std::string& text) {
    const NumberExpression e = evaluate_number_expression(text);
    REQUIRE_FALSE(e.ok);
    return e;
  };
  CHECK(error("pi/").error_at == 3);
  CHECK(error("pi/").problem == "expected a number or pi after '/'");
  CHECK(error("2*pj").error_at == 2);
  CHECK(error("2*pj").problem.find("unknown name 'pj'") != std::string::npos);
  CHECK(error("(1+2").error_at == 4);
  CHECK(error("(1+2").problem.find("expected ')'") != std::string::npos);
  CHECK(error("1+2)").error_at == 3);
  CHECK(error("2 3").error_at == 2);
  CHECK(error("1e").problem.find("exponent") != std::string::npos);
  CHECK(error("abc").error_at == 0);
  // deep nesting is refused, not recursed into without end
  CHECK(error(std::string(10000, '(') + "1").problem == "nested too deeply");
  CHECK(error(std::string(10000, '-') + "1").problem == "nested too deeply");
}

TEST_CASE("a world reads pi and arithmetic in every number, points and --set included") {
  const World w = world_from_yaml(kWorld, "t.yaml");
  CHECK(w.robots[0].init.heading == kPi / 4);
  const World p = world_from_yaml(with(kWorld, "position: [2, 1]", "position: [2*pi, -3*pi/4]"), "t.yaml");
  CHECK(p.robots[0].init.position.x == 2 * kPi);
  CHECK(p.robots[0].init.position.y == doctest::Approx(-3 * kPi / 4).epsilon(1e-15));
  const World s = world_from_yaml(kWorld, "t.yaml",
                                  {parse_override("robots[0].heading=-3*pi/4"), parse_override("time.dt=1e-3*5"),
                                   parse_override("controller.goal=[(1+2)/3, pi]")});
  CHECK(s.robots[0].init.heading == doctest::Approx(-3 * kPi / 4).epsilon(1e-15));
  CHECK(s.time.dt == doctest::Approx(0.005).epsilon(1e-15));
  CHECK(std::get<PotentialFieldSpec>(s.controller).goal.x == 1.0);
  CHECK(std::get<PotentialFieldSpec>(s.controller).goal.y == kPi);
  // integers may be arithmetic that comes out whole
  const World n = world_from_yaml(
      with(kWorld, "    position: [2, 1]", "    count: 2*3\n    position: {uniform: {min: [0, 0], max: [1, 1]}}"),
      "t.yaml");
  CHECK(n.robots.size() == 6);
}

TEST_CASE("an arithmetic error in a world points at the character, in the file and in --set") {
  // "heading: pi/" on line 6: the scalar starts at column 14, the missing operand is 3 further on
  const WorldError e = world_error_of(with(kWorld, "heading: pi/4", "heading: pi/"));
  INFO(e.what());
  CHECK(e.where() == "t.yaml:6:17");
  CHECK(e.key_path() == "robots[0].heading");
  CHECK(e.problem() == "expected a number or pi after '/' in 'pi/'");
  // inside a point: the item's own column plus the offset
  const WorldError q = world_error_of(with(kWorld, "position: [2, 1]", "position: [2, 1+*3]"));
  CHECK(q.where() == "t.yaml:5:21");  // the operand missing after the + at column 20
  CHECK(q.key_path() == "robots[0].position[1]");
  // a --set names itself and the character of its value
  const WorldError s = world_error_of(kWorld, {parse_override("robots[0].heading=2*pj")});
  CHECK(s.where() == "--set robots[0].heading=2*pj");
  CHECK(s.problem().find("unknown name 'pj'") != std::string::npos);
  CHECK(s.problem().find("(character 3 of the value)") != std::string::npos);
  // what is no arithmetic at all is simply not a number; 1/0 is not finite
  CHECK(world_error_of(with(kWorld, "heading: pi/4", "heading: north")).problem() == "must be a number, got north");
  CHECK(world_error_of(with(kWorld, "heading: pi/4", "heading: 1/0")).problem().find("must be finite") !=
        std::string::npos);
  CHECK(world_error_of(with(kWorld, "    position: [2, 1]", "    count: 5/2\n    position: [2, 1]"))
            .problem()
            .find("must be an integer") != std::string::npos);
}
