// The renderer: pixels land where the world says, shapes cover what they should, and the plotting
// kit's arithmetic (ticks, clipping, sizes) holds.
#include <doctest/doctest.h>

#include <cmath>

#include "support.hpp"
#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/pictures.hpp"
#include "swarmbox/render/plot.hpp"
#include "swarmbox/render/scene.hpp"
#include "swarmbox/sim/record.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

int color_distance(Color a, Color b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

// A robot at (7.5, 5) with radius 0.5 and an obstacle at (2.5, 2.5) with radius 1, in a 10 m square view.
const char* kPixelWorld = R"(name: pixels
time: {dt: 0.1, duration: 0.1}
physics: euler
view: {min: [0, 0], max: [10, 10]}
obstacles:
  - {center: [2.5, 2.5], radius: 1}
robots:
  - {model: single_integrator, radius: 0.5, position: [7.5, 5]}
controller: {type: potential_field, goal: [7.5, 5], beta: 0}
)";

}  // namespace

TEST_CASE("a robot lands at its pixel in its colour and an obstacle covers its true disc") {
  const World world = world_from_yaml(kPixelWorld, "pixels.yaml");
  FrameRecord frames(world, 10.0, 1.0);
  RunOptions options;
  options.observers.push_back(&frames);
  simulate(world, options);
  REQUIRE(frames.frames() == 2);

  const int w = 320, h = 200;
  auto canvas = make_canvas(w, h);
  const Viewport view({{0, 10}, {0, 10}}, w, h);
  // equal aspect: the 10 m square fits the height, 16 px margins
  const double ppm = (h - 32) / 10.0;
  CHECK(view.pixels_per_metre() == doctest::Approx(ppm));
  DrawList list;
  SceneOptions plain;
  plain.trail_seconds = 0;
  plain.time_label = plain.scale_bar = plain.title = false;
  const FrameState first = frames.read(0);
  draw_scene(list, world, {&first}, view, plain);
  Image image;
  canvas->render(list, colors::background, image);
  REQUIRE(image.width == w);
  REQUIRE(image.height == h);

  const Vec2 robot = view.to_pixel({7.5, 5});
  CHECK(robot.x == doctest::Approx(w / 2.0 + 2.5 * ppm));
  CHECK(robot.y == doctest::Approx(h / 2.0));
  CHECK(color_distance(image.at(static_cast<int>(robot.x), static_cast<int>(robot.y)), robot_color(0)) < 12);

  // the obstacle: its colour well inside radius R, background well outside
  const Vec2 c = view.to_pixel({2.5, 2.5});
  const double R = 1.0 * ppm;
  int inside = 0, outside = 0, inside_ok = 0, outside_ok = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double r = norm(Vec2{x + 0.5, y + 0.5} - c);
      if (r < R - 2) inside_ok += color_distance(image.at(x, y), colors::obstacle) < 12, ++inside;
      if (r > R + 2 && r < R + 20) outside_ok += image.at(x, y) == colors::background, ++outside;
    }
  CHECK(inside > 500);
  CHECK(inside_ok == inside);
  CHECK(outside_ok == outside);
  // background far from everything
  CHECK(image.at(5, 5) == colors::background);
  CHECK(image.at(w - 5, h - 5) == colors::background);
}

TEST_CASE("canvases are the size asked for and reject impossible sizes") {
  for (auto [w, h] : {std::pair{64, 48}, {1280, 720}, {333, 222}}) {
    auto canvas = make_canvas(w, h);
    Image image;
    canvas->render(DrawList{}, colors::white, image);
    CHECK(image.width == w);
    CHECK(image.height == h);
    CHECK(image.rgba.size() == static_cast<std::size_t>(w * h * 4));
  }
  CHECK_THROWS(make_canvas(4, 4));
  CHECK(parse_size("1280x720") == std::pair{1280, 720});
  CHECK_THROWS_AS(parse_size("1281x720"), std::invalid_argument);  // odd: no yuv420p
  CHECK_THROWS_AS(parse_size("big"), std::invalid_argument);
}

TEST_CASE("the rendered image's rows run top to bottom") {
  auto canvas = make_canvas(64, 64);
  DrawList list;
  list.rectangle({0, 0}, {64, 16}, colors::black);  // a band along the top
  Image image;
  canvas->render(list, colors::white, image);
  CHECK(image.at(32, 4) == colors::black);
  CHECK(image.at(32, 60) == colors::white);
}

TEST_CASE("nice ticks cover the range at round steps") {
  const auto t = nice_ticks(0.13, 9.7, 6);
  REQUIRE(t.size() >= 4);
  const double step = t[1] - t[0];
  CHECK((step == doctest::Approx(1.0) || step == doctest::Approx(2.0)));
  CHECK(t.front() >= 0.13);
  CHECK(t.back() <= 9.7);
  for (std::size_t i = 1; i < t.size(); ++i) CHECK(t[i] - t[i - 1] == doctest::Approx(step));
  CHECK(tick_label(-0.5, 0.5) == "\u22120.5");
  CHECK(tick_label(2.0, 1.0) == "2");
}

TEST_CASE("segments are clipped to the plot box") {
  const Box box{0, 0, 10, 10};
  Vec2 a{-5, 5}, b{15, 5};
  REQUIRE(clip_segment(a, b, box));
  CHECK(a.x == doctest::Approx(0));
  CHECK(b.x == doctest::Approx(10));
  Vec2 c{-5, -5}, d{-1, 20};
  CHECK_FALSE(clip_segment(c, d, box));
}

TEST_CASE("a data line reaches its last point even through many sub-pixel steps") {
  const Axes axes({0, 0, 100, 100}, {0, 10}, {0, 10});
  // a path converging geometrically: most steps are far below a pixel
  std::vector<Vec2> data;
  Vec2 p{0, 0};
  for (int k = 0; k < 2000; ++k, p = p + 0.01 * (Vec2{9, 9} - p)) data.push_back(p);
  DrawList list;
  axes.draw_line(list, data, 2.0, colors::black);
  REQUIRE_FALSE(list.empty());
  // the farthest vertex towards (9, 9) lies within a pixel or two of its pixel
  const Vec2 end = axes.to_pixel(data.back());
  double nearest = INFINITY;
  for (const Vertex& v : list.vertices()) nearest = std::min(nearest, norm(Vec2{v.x, v.y} - end));
  CHECK(nearest < 3.0);
  // and the line is one run: no segment starts far from where the previous one ended
  CHECK(list.vertices().size() < 12 * 200);
}
