// Benchmarks of the pictures: frames per second for a 1,000-robot world at 1280×720, to MP4 and to
// PNG frames (encoding in parallel), and the cost of one figure. Run: build/swarmbox_bench_render
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "swarmbox/io/world_loader.hpp"
#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/render/pictures.hpp"
#include "swarmbox/render/scene.hpp"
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

// Drawing and rasterizing alone, nothing encoded.
void BM_RenderOnly(benchmark::State& st) {
  const Run& run = swarm_run();
  auto canvas = make_canvas(1280, 720);
  const Viewport view(world_extent(swarm_world(), run.record), 1280, 720);
  DrawList list;
  Image image;
  std::size_t j = 0;
  for (auto _ : st) {
    list.clear();
    draw_scene(list, swarm_world(), run.frames, j++ % run.frames.frames(), view);
    canvas->render(list, colors::background, image);
  }
  st.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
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

BENCHMARK_MAIN();
