// Benchmarks of the pictures: frames per second for a 1,000-robot world at 1280×720, to MP4 and to
// PNG frames (encoding in parallel), and the cost of one figure. Run: build/swarmbox_bench_render
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/world_files/world_loader.hpp"
#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/render/pictures.hpp"
#include "swarmbox/render/scene.hpp"
#include "swarmbox/render/video.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/simulation.hpp"

using namespace swarmbox;
namespace fs = std::filesystem;

namespace {

// worlds/swarm_navigation.yaml: 1,000 unicycles past 9 obstacles for 10 s, 301 frames at 30 frames/s.
// The euler backend: the benchmark measures pictures, not contacts.
const World& swarm_world() {
  static const World world =
      load_world(std::string(SWARMBOX_SOURCE_DIR) + "/worlds/swarm_navigation.yaml", {parse_override("physics=euler")});
  return world;
}

struct Run {
  Record record{swarm_world()};
  FrameRecord frames{swarm_world(), 30.0, 1.0};
  RunResult result;
  Run() {
    RunOptions options;
    options.observers = {&record, &frames};
    result = simulate(swarm_world(), options);
  }
};

const Run& swarm_run() {
  static const Run run;
  return run;
}

void BM_Pictures(benchmark::State& st, bool video, bool frames) {
  const Run& run = swarm_run();
  const fs::path dir = fs::temp_directory_path() / "swarmbox-bench-render";
  OutputOptions o;
  o.plots = false;
  o.video = video;
  o.frames = frames;
  for (auto _ : st) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_pictures(swarm_world(), run.record, &run.frames, run.result, o, dir);
  }
  fs::remove_all(dir);
  st.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(run.frames.frames()) * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

// Flocks on a radius network (edges drawn) at 1,000, 10,000 and 100,000 robots, to MP4: the
// lattice starts of worlds/flocking_swarm_*.yaml (or, with `uniform`, uniform random starts over
// the same square: overlaps, contact rings), euler, 5, 2 and 0.5 s of it (or `seconds`).
struct FlockRun {
  World world;
  std::optional<Record> record;
  std::optional<FrameRecord> frames;
  RunResult result;
  explicit FlockRun(std::int64_t n, bool uniform = false, double seconds = 0.0) {
    const double side = std::sqrt(static_cast<double>(n)) - 1.0;
    const double duration = seconds > 0 ? seconds : n <= 1000 ? 5.0 : n <= 10000 ? 2.0 : 0.5;
    const std::string box = "min: [0, 0], max: [" + std::to_string(side) + ", " + std::to_string(side) + "]";
    world = world_from_yaml(
        "name: flock\nseed: 1\nphysics: euler\ntime: {dt: 0.01, duration: " + std::to_string(duration) +
            "}\nrobots:\n  - model: double_integrator\n    radius: 0.1\n    count: " + std::to_string(n) +
            "\n    position: " + (uniform ? "{uniform: {" + box + "}}" : "{lattice: {" + box + ", jitter: 0.6}}") +
            "\n    velocity: {normal: {mean: [1, 0.3], std: 0.5}}\n"
            "network: {type: radius, rho: 1.7}\ncontroller: {type: flocking, alpha: 0.5, "
            "beta: 0.05, gamma: 0.1, separation: {kind: power, n: 1}}\n",
        "flock.yaml");
    record.emplace(world);
    frames.emplace(world, 30.0, 1.0);
    RunOptions options;
    options.observers = {&*record, &*frames};
    result = simulate(world, options);
  }
};

// The video of a flock's run: its frames drawn and encoded, as `swarmbox run --video` writes them.
void flock_video(benchmark::State& st, const FlockRun& run) {
  const fs::path dir = fs::temp_directory_path() / "swarmbox-bench-render-flock";
  OutputOptions o;
  o.plots = false;
  o.video = true;
  for (auto _ : st) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_pictures(run.world, *run.record, &*run.frames, run.result, o, dir);
  }
  fs::remove_all(dir);
  st.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(run.frames->frames()) * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

// Arguments: robots, and 1 for uniform random starts (0: lattice).
void BM_FlockVideo(benchmark::State& st) {
  flock_video(st, FlockRun(st.range(0), st.range(1) != 0));
}

// The same over 2 s of the flock (61 frames): the 100,000-robot row above is 16 frames, in which
// the first frame (drawn into fresh memory) and the encoder's start and flush weigh a fifth.
void BM_FlockVideoLong(benchmark::State& st) {
  flock_video(st, FlockRun(st.range(0), st.range(1) != 0, 2.0));
}

// Drawing and rasterizing one frame alone (on the CPU, as video frames are), nothing encoded.
void BM_RenderOnly(benchmark::State& st) {
  const Run& run = swarm_run();
  const Viewport view(world_extent(swarm_world(), run.record), 1280, 720);
  SplatLayer layer;
  Image image;
  std::size_t j = 0;
  FrameState frame;
  for (auto _ : st) {
    run.frames.read(j++ % run.frames.frames(), frame);
    splat_scene(layer, swarm_world(), {&frame}, view);
    layer.rasterize(colors::background, image);
  }
  st.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

// Frame j of a flock read back, drawn and rasterized on the CPU (splat_layer.hpp), as a video's are.
void draw_flock_frame(const FlockRun& run, const Viewport& view, std::size_t j, SplatLayer& layer, FrameState& frame,
                      Image& image) {
  run.frames->read(j, frame);
  splat_scene(layer, run.world, {&frame}, view);
  layer.rasterize(colors::background, image);
}

// One flock frame drawn, nothing encoded: the part of BM_FlockVideo that grows with the swarm.
void BM_FlockFrame(benchmark::State& st) {
  const FlockRun run(st.range(0), st.range(1) != 0);
  const Viewport view(world_extent(run.world, *run.record), 1280, 720);
  SplatLayer layer;
  FrameState frame;
  Image image;
  std::size_t j = 0;
  for (auto _ : st) draw_flock_frame(run, view, j++ % run.frames->frames(), layer, frame, image);
  st.counters["shapes"] = static_cast<double>(layer.shapes());
  st.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

// The anchor of BM_FlockVideo: the same flock's frames, drawn beforehand and kept in memory, through
// the same encoder alone (what the video would cost if drawing were free).
void BM_EncodeOnly(benchmark::State& st) {
  const FlockRun run(st.range(0), st.range(1) != 0);
  const Viewport view(world_extent(run.world, *run.record), 1280, 720);
  SplatLayer layer;
  FrameState frame;
  std::vector<Image> images(run.frames->frames());
  for (std::size_t j = 0; j < images.size(); ++j) draw_flock_frame(run, view, j, layer, frame, images[j]);
  const fs::path file = fs::temp_directory_path() / "swarmbox-bench-encode.mp4";
  for (auto _ : st) {
    VideoEncoder encoder(file, 1280, 720, 30.0);
    for (const Image& image : images) encoder.add(image);
    encoder.finish();
  }
  fs::remove(file);
  st.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(images.size()) * static_cast<double>(st.iterations()),
                                                   benchmark::Counter::kIsRate);
}

void BM_TrajectoriesFigure(benchmark::State& st) {
  const Run& run = swarm_run();
  auto canvas = make_canvas(1280, 720);
  Image image;
  for (auto _ : st) {
    const Figure f = trajectories_figure(swarm_world(), run.record, 1280, 720);
    canvas->render(f.list, colors::background, image);
  }
}

}  // namespace

BENCHMARK(BM_RenderOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Pictures, video_mp4, true, false)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK_CAPTURE(BM_Pictures, png_frames, false, true)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_TrajectoriesFigure)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FlockVideo)
    ->Args({1000, 0})
    ->Args({10000, 0})
    ->Args({100000, 0})
    ->Args({1000, 1})
    ->Args({10000, 1})
    ->Args({100000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_FlockVideoLong)->Args({100000, 0})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

BENCHMARK(BM_EncodeOnly)->Args({10000, 0})->Args({100000, 0})->Args({100000, 1})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

BENCHMARK(BM_FlockFrame)
    ->Args({1000, 0})
    ->Args({10000, 0})
    ->Args({100000, 0})
    ->Args({1000, 1})
    ->Args({10000, 1})
    ->Args({100000, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
