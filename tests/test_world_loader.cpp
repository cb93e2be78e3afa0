// World files: what loads, and for every class of mistake, an error naming file, line, column and key.
#include <doctest/doctest.h>

#include <string>

#include "support.hpp"
#include "swarmbox/world_files/world_loader.hpp"

using namespace swarmbox;
using swarmbox::testing::world_error_of;

namespace {

// A valid world; the tests below break one thing at a time. Line numbers matter: keep the layout.
const std::string kValid = R"(name: test world
seed: 7
time: {dt: 0.01, duration: 1}
obstacles:
  - {center: [4, 4], radius: 0.2}
robots:
  - model: unicycle
    radius: 0.05
    position: [2, 1]
    speed: 1
    heading: 0.5
controller:
  type: potential_field
  goal: [6, 6]
  beta: 1
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, "test world lacks '" << from << "'");
  return text.replace(at, from.size(), to);
}

void check_error(const WorldError& e, const std::string& where, const std::string& key, const std::string& words) {
  INFO("message: " << std::string(e.what()));
  CHECK(e.where() == where);
  CHECK(e.key_path() == key);
  CHECK(std::string(e.what()).find(words) != std::string::npos);
}

}  // namespace

TEST_CASE("a valid world loads with every value and default in place") {
  const World w = world_from_yaml(kValid, "t.yaml");
  CHECK(w.name == "test world");
  CHECK(w.seed == 7);
  CHECK(w.time.steps == 100);
  CHECK(w.physics == Physics::box2d);
  REQUIRE(w.obstacles.size() == 1);
  CHECK(w.obstacles[0].radius == 0.2);
  REQUIRE(w.robots.size() == 1);
  CHECK(w.robots[0].model == Model::unicycle);
  CHECK(w.robots[0].init.heading == 0.5);
  const auto& spec = std::get<PotentialFieldSpec>(w.controller);
  CHECK(spec.alpha == 1.0);
  CHECK(spec.k2 == 10.0);
  CHECK(spec.goal_tolerance == 0.2);
  CHECK(std::isinf(spec.vmax));
}

TEST_CASE("a YAML syntax error names the line") {
  const WorldError e = world_error_of(replace(kValid, "goal: [6, 6]", "goal: [6, 6"));
  CHECK(e.where().rfind("t.yaml:", 0) == 0);
  CHECK(std::string(e.what()).find("YAML syntax error") != std::string::npos);
}

TEST_CASE("an unknown key is rejected with the nearest known key suggested") {
  check_error(world_error_of(replace(kValid, "  beta: 1", "  bta: 1")), "t.yaml:15:3", "controller.bta",
              "did you mean 'beta'?");
  check_error(world_error_of(replace(kValid, "seed: 7", "sed: 7")), "t.yaml:2:1", "sed", "did you mean 'seed'?");
}

TEST_CASE("a key that belongs to another model is rejected with the reason") {
  check_error(world_error_of(replace(kValid, "model: unicycle", "model: single_integrator")), "t.yaml:10:5",
              "robots[0].speed", "only unicycle robots take 'speed'");
}

TEST_CASE("a wrong type is rejected") {
  check_error(world_error_of(replace(kValid, "radius: 0.05", "radius: big")), "t.yaml:8:13", "robots[0].radius",
              "must be a number, got big");
  check_error(world_error_of(replace(kValid, "radius: 0.05", "radius: \"0.05\"")), "t.yaml:8:13", "robots[0].radius",
              "must be a number, got the string");
  check_error(world_error_of(replace(kValid, "goal: [6, 6]", "goal: 6")), "t.yaml:14:9", "controller.goal",
              "must be a point [x, y]");
  check_error(world_error_of(replace(kValid, "position: [2, 1]", "position: [2, 1, 3]")), "t.yaml:9:15",
              "robots[0].position", "must be a point [x, y]");
}

TEST_CASE("dt and duration must be positive") {
  check_error(world_error_of(replace(kValid, "dt: 0.01", "dt: 0")), "t.yaml:3:12", "time.dt", "must be > 0, got 0");
  check_error(world_error_of(replace(kValid, "dt: 0.01", "dt: -0.1")), "t.yaml:3:12", "time.dt", "must be > 0");
  check_error(world_error_of(replace(kValid, "duration: 1", "duration: 0")), "t.yaml:3:28", "time.duration",
              "must be > 0");
}

TEST_CASE("negative radii are rejected") {
  check_error(world_error_of(replace(kValid, "radius: 0.05", "radius: -1")), "t.yaml:8:13", "robots[0].radius",
              "must be ≥ 0, got -1");
  check_error(world_error_of(replace(kValid, "radius: 0.2}", "radius: -0.2}")), "t.yaml:5:30", "obstacles[0].radius",
              "must be ≥ 0");
}

TEST_CASE("count must be at least 1") {
  check_error(world_error_of(replace(kValid, "    radius: 0.05\n", "    radius: 0.05\n    count: 0\n")), "t.yaml:9:12",
              "robots[0].count", "must be ≥ 1, got 0");
}

TEST_CASE("NaN and infinity are rejected where a finite number is needed") {
  check_error(world_error_of(replace(kValid, "speed: 1", "speed: .nan")), "t.yaml:10:12", "robots[0].speed", "NaN");
  check_error(world_error_of(replace(kValid, "dt: 0.01", "dt: .inf")), "t.yaml:3:12", "time.dt", "must be finite");
  // vmax may be infinite: no saturation
  CHECK_NOTHROW(world_from_yaml(replace(kValid, "  beta: 1", "  beta: 1\n  vmax: .inf"), "t.yaml"));
}

TEST_CASE("a controller that cannot drive the robots' model is rejected") {
  const std::string yaml =
      replace(replace(kValid, "model: unicycle", "model: double_integrator"), "    speed: 1\n    heading: 0.5\n", "");
  check_error(world_error_of(yaml), "t.yaml:7:12", "robots[0].model", "drives single_integrator and unicycle");
}

TEST_CASE("a robot that starts inside an obstacle is rejected") {
  check_error(world_error_of(replace(kValid, "position: [2, 1]", "position: [4.1, 4]")), "t.yaml:9:15",
              "robots[0].position", "starts inside obstacle 0");
}

TEST_CASE("missing keys and bad choices and duplicate keys are rejected") {
  check_error(world_error_of(replace(kValid, "  goal: [6, 6]\n", "")), "t.yaml:13:3", "controller.goal",
              "missing required key 'goal'");
  check_error(world_error_of(replace(kValid, "model: unicycle", "model: unicycel")), "t.yaml:7:12", "robots[0].model",
              "did you mean 'unicycle'?");
  check_error(world_error_of(replace(kValid, "seed: 7\n", "seed: 7\nseed: 8\n")), "t.yaml:3:1", "seed",
              "duplicate key");
  check_error(world_error_of(replace(kValid, "    radius: 0.05\n", "    radius: 0.05\n    count: 3\n")), "t.yaml:10:15",
              "robots[0].position", "puts them on top of each other");
}

// Before (issue 50): go_to_pose on single integrators loaded, and the robot ended 46 m from its pose.
TEST_CASE("go_to_pose is refused at load for robots it cannot steer") {
  for (const std::string model : {"single_integrator", "unicycle", "double_integrator"}) {
    CAPTURE(model);
    const WorldError e = world_error_of("name: t\ntime: {dt: 0.01, duration: 1}\nrobots:\n  - model: " + model +
                                        "\n    position: [[0, 0]]\ncontroller: {type: go_to_pose, poses: [[1, 1, 0]]}\n");
    CHECK(testing::has(e.what(), "the go_to_pose controller drives unicycle_kinematic and differential_drive robots, not " + model));
  }
}

TEST_CASE("--set overrides a value and passes the same validation") {
  const World w = world_from_yaml(kValid, "t.yaml",
                                  {parse_override("controller.beta=20"), parse_override("robots[0].heading=3.14159"),
                                   parse_override("physics=euler"), parse_override("robots[0].position=[1, 2]")});
  CHECK(std::get<PotentialFieldSpec>(w.controller).beta == 20.0);
  CHECK(w.robots[0].init.heading == 3.14159);
  CHECK(w.physics == Physics::euler);
  CHECK(w.robots[0].init.position.x == 1.0);
  // a key the file does not have is added, then validated like any other
  CHECK(
      std::get<PotentialFieldSpec>(world_from_yaml(kValid, "t.yaml", {parse_override("controller.vmax=2")}).controller)
          .vmax == 2.0);

  // errors in an override name the --set, not a line of the file
  check_error(world_error_of(kValid, {parse_override("robots[0].radius=-1")}), "--set robots[0].radius=-1",
              "robots[0].radius", "must be ≥ 0, got -1");
  check_error(world_error_of(kValid, {parse_override("controller.bta=2")}), "--set controller.bta=2", "controller.bta",
              "did you mean 'beta'?");
  check_error(world_error_of(kValid, {parse_override("robots[3].radius=1")}), "--set robots[3].radius=1",
              "robots[3].radius", "index out of range");
  CHECK_THROWS_AS(parse_override("controller.beta"), WorldError);
}

TEST_CASE("random initial conditions are seeded and reproducible") {
  const std::string yaml =
      replace(kValid, "position: [2, 1]", "count: 50\n    position: {normal: {mean: [0, 0], std: 0.5}}");
  const World a = world_from_yaml(yaml, "t.yaml"), b = world_from_yaml(yaml, "t.yaml");
  const World c = world_from_yaml(replace(yaml, "seed: 7", "seed: 8"), "t.yaml");
  REQUIRE(a.robots.size() == 50);
  double mean_x = 0.0;
  for (std::size_t i = 0; i < 50; ++i) {
    CHECK(a.robots[i].init.position.x == b.robots[i].init.position.x);
    mean_x += a.robots[i].init.position.x / 50;
  }
  CHECK(a.robots[0].init.position.x != c.robots[0].init.position.x);
  CHECK(std::abs(mean_x) < 0.3);  // 4 standard errors of the mean
}

TEST_CASE("a control character in a world file is refused at its line and column") {
  // a NUL made the YAML reader decode bytes that are not UTF-8, and every output that quotes the
  // world threw (the fuzzer's crash-ff6b06ea, in tests/fuzz/corpus/control_character.yaml)
  const std::string base = "time: {dt: 0.1, duration: 1}\nrobots:\n  - {model: single_integrator, position: [[0, 0]]}\n";
  for (const std::string& bad : {std::string("name: a\x01") + '\0' + "b\n", std::string("name: a\x05") + "b\n",
                                std::string("name: a\x7f") + "b\n"}) {
    const WorldError e = world_error_of(bad + base);
    CHECK(e.line() == 1);
    CHECK(e.column() == 8);
    CHECK(e.problem().find("control character") != std::string::npos);
  }
  // tabs, newlines and carriage returns are text
  CHECK_NOTHROW(world_from_yaml("name:\ta\r\n" + base, "t.yaml"));
}
