// A world's own shapes (`draw:`): read with located errors, drawn dashed on trajectories.png and
// every frame, listed in the legend.
#include <doctest/doctest.h>

#include <cstdlib>

#include "support.hpp"
#include "swarmbox/render/image.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

const std::string kWorld = R"(name: drawn
time: {dt: 0.05, duration: 2}
physics: euler
robots:
  - {model: single_integrator, radius: 0.1, position: [[-2, -1], [2, -1], [0, 2]]}
network: {type: graph, named: path}
controller: {type: consensus, gain: 0.5}
)";

const std::string kDraw = R"(draw:
  - {polyline: [[1, 0], [0, 1], [-1, 0], [0, -1]], closed: true, label: target square}
  - {points: [[3, 3]], label: waypoint}
  - {circle: {center: [0, 0], radius: 3.5}, label: arena}
  - {network: final}
)";

// pixels within a few levels of the colour (antialiased edges aside)
std::size_t pixels_near(const Image& image, Color c) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Color p = image.at(x, y);
      n += std::abs(p.r - c.r) < 6 && std::abs(p.g - c.g) < 6 && std::abs(p.b - c.b) < 6;
    }
  return n;
}

constexpr Color kFirstShape{90, 90, 102, 255}, kThirdShape{51, 115, 115, 255};

}  // namespace

TEST_CASE("draw: shapes are read with their parts and refused where they are wrong") {
  const World w = world_from_yaml(kWorld + kDraw, "t.yaml");
  REQUIRE(w.draw.size() == 4);
  CHECK(w.draw[0].kind == DrawItem::Kind::polyline);
  CHECK(w.draw[0].closed);
  CHECK(w.draw[0].points.size() == 4);
  CHECK(w.draw[1].label == "waypoint");
  CHECK(w.draw[2].radius == 3.5);
  CHECK(w.draw[3].kind == DrawItem::Kind::network);
  CHECK(world_error_of(kWorld + "draw: [{polyline: [[0, 0]]}]\n").problem().find("at least two points") !=
        std::string::npos);
  CHECK(world_error_of(kWorld + "draw: [{points: [[0, 0]], circle: {center: [0, 0], radius: 1}}]\n").problem().find(
            "one shape per entry") != std::string::npos);
  const WorldError radius = world_error_of(kWorld + "draw: [{circle: {center: [0, 0], radius: -1}}]\n");
  CHECK(radius.key_path() == "draw[0].circle.radius");
  CHECK(radius.line() == 8);
  CHECK(world_error_of(kWorld + "draw: [{points: [[0, 0]], lable: x}]\n").problem().find("did you mean 'label'") !=
        std::string::npos);
  CHECK(world_error_of(kWorld + "draw: {network: initial}\n").key_path() == "draw.network");
}

TEST_CASE("draw: shapes appear on trajectories.png and on every frame") {
  const ScratchFolder dir("user-drawings");
  write_text(dir.path() / "plain.yaml", kWorld);
  write_text(dir.path() / "drawn.yaml", kWorld + kDraw);
  for (const char* name : {"plain", "drawn"})
    REQUIRE(swarmbox_cli({"run", dir / (std::string(name) + ".yaml"), "--out", dir / name, "--frames", "-q"}).status ==
            0);
  const Image plain = read_png(dir.path() / "plain" / "trajectories.png");
  const Image drawn = read_png(dir.path() / "drawn" / "trajectories.png");
  CHECK(pixels_near(plain, kFirstShape) < 20);
  CHECK(pixels_near(drawn, kFirstShape) > 100);  // the square (dashed), and its legend entry
  CHECK(pixels_near(drawn, kThirdShape) > 500);  // the arena
  const Image frame = read_png(dir.path() / "drawn" / "frames" / "frame_000040.png");
  CHECK(pixels_near(frame, kThirdShape) > 500);
  CHECK(pixels_near(read_png(dir.path() / "plain" / "frames" / "frame_000040.png"), kThirdShape) < 20);
}
