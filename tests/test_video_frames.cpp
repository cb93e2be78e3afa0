// Video frames at swarm scale: the CPU layer (splat_layer.hpp) puts its pixels where the shapes
// are, in drawing order, and looks like the canvas's own triangles; frames come back from the
// record's spool as they went in, with memory that does not grow with the number of frames; and
// frame PNGs are the same bytes whatever the number of threads.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "support.hpp"
#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/render/scene.hpp"
#include "swarmbox/render/splat_layer.hpp"
#include "swarmbox/sim/record.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

struct Pixel {
  int r, g, b, a;
};

Pixel at(const SplatLayer& layer, int x, int y) {
  const std::uint8_t* p = layer.pixels().data() + (static_cast<std::size_t>(y) * layer.width() + x) * 4;
  return {p[0], p[1], p[2], p[3]};
}

// A flock on a radius network, lattice starts with jitter.
std::string flock_yaml(int count, double side, double duration) {
  return "name: flock\nseed: 3\nphysics: euler\ntime: {dt: 0.01, duration: " + std::to_string(duration) +
         "}\nrobots:\n  - model: double_integrator\n    radius: 0.1\n    count: " + std::to_string(count) +
         "\n    position: {lattice: {min: [0, 0], max: [" + std::to_string(side) + ", " + std::to_string(side) +
         "], jitter: 0.6}}\n    velocity: {normal: {mean: [1, 0.3], std: 0.5}}\n"
         "network: {type: radius, rho: 1.7}\ncontroller: {type: flocking, alpha: 0.5, "
         "beta: 0.05, gamma: 0.1, separation: {kind: power, n: 1}}\n";
}

}  // namespace

TEST_CASE("the splat layer covers a disc, a segment and a triangle where they are, in drawing order") {
  SplatLayer layer;
  layer.reset(100, 60);
  const Color red{200, 0, 0, 255}, blue{0, 0, 200, 255};
  layer.disc({20, 20}, 5, red);
  layer.line({40, 40}, {90, 40}, 2, with_alpha(blue, 0.5));
  layer.triangle({60, 5}, {80, 5}, {70, 25}, red);
  layer.disc({70, 10}, 2, blue);  // over the triangle
  layer.rasterize();
  REQUIRE(layer.pixels().size() == 100u * 60 * 4);
  // the disc: opaque inside, nothing a pixel beyond its edge, partial on it
  CHECK(at(layer, 19, 19).r == 200);
  CHECK(at(layer, 19, 19).a == 255);
  CHECK(at(layer, 27, 19).a == 0);
  CHECK(at(layer, 19, 26).a == 0);
  const int edge = at(layer, 24, 22).a;  // pixel centre 5.15 px from the centre: a third covered
  CHECK(edge > 60);
  CHECK(edge < 200);
  // the segment: half opacity, premultiplied, 2 px wide, ends flat at x = 40 and 90
  CHECK(at(layer, 60, 39).a == doctest::Approx(128).epsilon(0.02));
  CHECK(at(layer, 60, 39).b == doctest::Approx(100).epsilon(0.02));
  CHECK(at(layer, 60, 42).a == 0);
  CHECK(at(layer, 38, 39).a == 0);
  CHECK(at(layer, 92, 39).a == 0);
  // the triangle under the later disc
  CHECK(at(layer, 69, 15).r == 200);
  CHECK(at(layer, 69, 9).b == 200);
  CHECK(at(layer, 69, 9).r == 0);
  CHECK(at(layer, 55, 15).a == 0);
  // rows outside every shape are untouched
  for (int x = 0; x < 100; ++x) CHECK(at(layer, x, 55).a == 0);
  // over a background: opaque, the background where nothing is, the shapes where they are
  Image image;
  layer.rasterize(colors::background, image);
  REQUIRE(image.width == 100);
  CHECK(image.at(5, 55) == colors::background);
  CHECK(image.at(19, 19) == red);
  CHECK(image.at(60, 39).a == 255);
  CHECK(image.at(60, 39).b > 150);
}

TEST_CASE("shapes off the layer, or not finite, are dropped") {
  SplatLayer layer;
  layer.reset(32, 32);
  layer.disc({-50, 10}, 3, colors::black);
  layer.line({10, 10}, {std::nan(""), 5}, 1, colors::black);
  layer.triangle({40, 40}, {50, 40}, {45, 50}, colors::black);
  CHECK(layer.empty());
  layer.rasterize();
  for (std::uint8_t byte : layer.pixels()) CHECK(byte == 0);
}

TEST_CASE("a layer drawn in parts on the workers is the layer drawn on one thread") {
  const Color red{200, 0, 0, 255}, blue{0, 0, 200, 160};
  // shape k of 600: discs, segments, triangles and rings, overlapping, some off the layer
  auto draw = [&](SplatLayer& into, int k) {
    const double x = std::fmod(k * 7.3, 130.0) - 5, y = std::fmod(k * 3.1, 70.0);
    switch (k % 4) {
      case 0: into.disc({x, y}, 1 + k % 5, red); break;
      case 1: into.line({x, y}, {x + 9, y + k % 7}, 0.8, blue); break;
      case 2: into.triangle({x, y}, {x + 4, y + 1}, {x + 1, y + 5}, red); break;
      default: into.circle({x, y}, 3, 1.5, blue);
    }
  };
  SplatLayer serial;
  serial.reset(121, 67);  // a width that is no multiple of four
  serial.disc({60, 30}, 20, with_alpha(colors::black, 0.3));
  for (int k = 0; k < 600; ++k) draw(serial, k);
  serial.disc({10, 10}, 4, red);
  serial.rasterize();
  for (const std::size_t parts : {1, 2, 3, 5}) {
    CAPTURE(parts);
    SplatLayer layer;
    layer.reset(121, 67);
    layer.disc({60, 30}, 20, with_alpha(colors::black, 0.3));
    layer.begin_parts(parts);
    std::vector<int> order(parts);
    for (std::size_t p = 0; p < parts; ++p) order[p] = static_cast<int>(parts - 1 - p);  // last part first
    for (const int p : order)
      for (int k = 600 * p / static_cast<int>(parts); k < 600 * (p + 1) / static_cast<int>(parts); ++k)
        draw(layer.piece(static_cast<std::size_t>(p)), k);
    layer.end_parts();
    layer.disc({10, 10}, 4, red);
    CHECK(layer.shapes() == serial.shapes());
    SplatLayer moved = std::move(layer);  // a layer moved keeps its pieces' shapes in order
    moved.rasterize();
    CHECK(moved.pixels() == serial.pixels());
  }
}

TEST_CASE("shapes at a layer's right edge are cut there, not spilled or changed") {
  // the same shapes on a layer 37 px wide and on one 64 px wide: the first 37 columns agree
  const Color red{200, 0, 0, 255}, blue{0, 0, 200, 128};
  auto shapes = [&](SplatLayer& layer) {
    layer.disc({35.3, 5}, 3, red);                // small: drawn over its box's whole rows
    layer.line({30, 12}, {40, 15}, 0.8, blue);    // small, crossing the edge
    layer.line({5, 20}, {45, 26}, 1.5, blue);     // long: its span narrowed row by row
    layer.circle({34, 30}, 6, 1.5, red);          // a ring with a hole
    layer.triangle({33, 2}, {39, 4}, {34, 9}, blue);
  };
  SplatLayer narrow, wide;
  narrow.reset(37, 34);
  wide.reset(64, 34);
  shapes(narrow);
  shapes(wide);
  narrow.rasterize();
  wide.rasterize();
  int drawn = 0;
  for (int y = 0; y < 34; ++y)
    for (int x = 0; x < 37; ++x) {
      const Pixel a = at(narrow, x, y), b = at(wide, x, y);
      CHECK((a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a));
      drawn += a.a > 0;
    }
  CHECK(drawn > 100);
}

TEST_CASE("discs, rings and segments cut to where they can cover draw the same bytes as whole-pixel boxes") {
  // thousands of them, of every size, angle and subpixel offset, from hairlines to wide strokes,
  // some reaching in from far off the layer, polylines with their round joins, translucent over one
  // another: the pixels a cut box leaves out must all be ones the shape would have left as they were
  std::mt19937 random(7);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
  const Color colours[] = {{200, 0, 0, 255}, {0, 90, 200, 140}, {20, 160, 60, 60}, {40, 40, 40, 255}};
  auto draw = [&](SplatLayer& layer, std::uint32_t seed) {
    random.seed(seed);
    for (int k = 0; k < 4000; ++k) {
      const Vec2 a{uniform(-8, 139), uniform(-8, 105)};
      const Color c = colours[k % 4];
      switch (k % 5) {
        case 0: layer.disc(a, uniform(0.05, 12), c); break;
        case 1: layer.circle(a, uniform(0.3, 9), uniform(0.2, 3), c); break;
        case 2: {  // short segments at any angle, and the axes' and diagonals' own
          const double angle = k % 15 == 2 ? (k % 4) * 0.7853981633974483 : uniform(0, 6.283185307179586);
          const double length = uniform(0.05, 9);
          layer.line(a, a + Vec2{length * std::cos(angle), length * std::sin(angle)}, uniform(0.1, 4), c);
          break;
        }
        case 3: layer.line(a, {uniform(-1e5, 1e5), uniform(-1e5, 1e5)}, uniform(0.2, 2), c); break;  // from far away
        default: layer.polyline({a, a + Vec2{uniform(-6, 6), uniform(-6, 6)}, a + Vec2{uniform(-6, 6), uniform(-6, 6)}},
                                uniform(0.5, 3), c);
      }
    }
  };
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    SplatLayer cut, whole;
    cut.reset(131, 97);  // a width that is no multiple of four
    whole.reset(131, 97);
    whole.cut_boxes_to_support(false);
    draw(cut, seed);
    draw(whole, seed);
    cut.rasterize();
    whole.rasterize();
    CHECK(cut.pixels() == whole.pixels());
  }
}

TEST_CASE("a frame splatted on the CPU looks like the canvas's own triangles, labels included") {
  const World world = world_from_yaml(flock_yaml(400, 19, 0.3), "flock.yaml");
  Record record(world);
  FrameRecord frames(world, 10.0, 1.0);
  RunOptions options;
  options.observers = {&record, &frames};
  simulate(world, options);
  const int w = 640, h = 360;
  auto canvas = make_canvas(w, h);
  const Viewport view(world_extent(world, record), w, h);
  const FrameState first = frames.read(frames.frames() - 2), last = frames.read(frames.frames() - 1);
  DrawList list;
  Image gl, splat;
  draw_scene(list, world, {&first, &last}, view);  // with trails, labels and the scale bar
  canvas->render(list, colors::background, gl);
  SplatLayer layer;
  splat_scene(layer, world, {&first, &last}, view);
  CHECK(layer.shapes() > 400);
  layer.rasterize(colors::background, splat);
  // the same picture up to anti-aliasing: tiny mean difference, few pixels that differ visibly
  double total = 0;
  std::size_t visible = 0, drawn = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Color a = gl.at(x, y), b = splat.at(x, y);
      const int d = std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
      total += d;
      visible += d > 60;
      drawn += !(a == colors::background);
    }
  const double pixels = static_cast<double>(w) * h;
  MESSAGE("mean difference ", total / pixels, ", visibly different ", visible, " of ", drawn, " drawn pixels");
  CHECK(drawn > 10'000);
  CHECK(total / pixels < 1.5);
  CHECK(static_cast<double>(visible) < 0.03 * static_cast<double>(drawn));
}

TEST_CASE("frames come back from the spool as recorded, and memory does not grow with their number") {
  const World world = world_from_yaml(flock_yaml(100, 9, 20.0), "flock.yaml");
  FrameRecord frames(world, 100.0, 1.0);  // 2,001 frames
  struct Check : StepObserver {
    const FrameRecord* frames;
    std::size_t seen = 0, max_memory = 0;
    double x17 = 0;  // robot 17's x at step 1000 (frame 1000)
    void observe(const State& s, const Controls&) override {
      max_memory = std::max(max_memory, frames->memory_bytes());
      if (s.step == 1000) x17 = s.x[17];
    }
  } check;
  check.frames = &frames;
  RunOptions options;
  options.observers = {&frames, &check};
  simulate(world, options);
  REQUIRE(frames.frames() == 2001);
  const FrameState f = frames.read(1000);
  CHECK(f.time == doctest::Approx(10.0));
  CHECK(f.x.size() == 100);
  CHECK(f.x[17] == static_cast<float>(check.x17));
  CHECK(frames.read(0).time == 0.0);
  CHECK_THROWS_AS(frames.read(2001), std::out_of_range);
  // one frame's buffer and each frame's step and time, not 2,001 frames' states (4.2 MB)
  const std::size_t bound = 100 * FrameRecord::kBytesPerRobot + 2001 * 16;
  CHECK(check.max_memory <= bound);
  CHECK(frames.memory_bytes() <= bound);
}

TEST_CASE("frame PNGs are the same bytes on 1, 2 and 3 worker threads") {
  ScratchFolder dir("frame-threads");
  const fs::path world = dir.path() / "flock.yaml";
  // big enough for the layer to be split over the workers
  write_text(world, flock_yaml(3000, 54, 0.2));
  auto frames_with = [&](int threads) {
    const fs::path out = dir.path() / ("out" + std::to_string(threads));
    const std::string command = "SWARMBOX_THREADS=" + std::to_string(threads) + " " SWARMBOX_BINARY " run " +
                                world.string() + " --out " + out.string() +
                                " -q --no-plots --frames --fps 10 --size 640x360 > /dev/null";
    REQUIRE(std::system(command.c_str()) == 0);
    std::string bytes;
    for (int j = 0; j < 3; ++j) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.png", j);
      bytes += read_text(out / "frames" / name);
    }
    return bytes;
  };
  const std::string one = frames_with(1);
  CHECK(one.size() > 100'000);
  CHECK(frames_with(2) == one);
  CHECK(frames_with(3) == one);
}
