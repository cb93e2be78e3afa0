#include "swarmbox/render/pictures.hpp"
#include "swarmbox/render/filmstrip.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "swarmbox/render/canvas.hpp"
#include "swarmbox/render/figures.hpp"
#include "swarmbox/render/scene.hpp"
#include "swarmbox/render/splat_layer.hpp"
#include "swarmbox/render/video.hpp"
#include "work_queue.hpp"

namespace swarmbox {
namespace fs = std::filesystem;
namespace {

using SharedImage = std::shared_ptr<const Image>;

constexpr const char* kFrameRenderer = "swarmbox's CPU rasterizer (analytic anti-aliasing)";

// Frame buffers go round between the renderer and the encoders instead of being allocated anew:
// a 1280×720 frame is 3.7 MB, and fresh pages cost more than the copy into them.
class ImagePool {
 public:
  std::shared_ptr<Image> take() {
    std::lock_guard lock(mutex_);
    if (free_.empty()) return std::make_shared<Image>();
    auto image = std::move(free_.back());
    free_.pop_back();
    return image;
  }
  // an image comes back once every encoder has let go of it
  SharedImage share(std::shared_ptr<Image> image) {
    Image* raw = image.get();
    auto keeper = std::make_shared<std::shared_ptr<Image>>(std::move(image));
    return SharedImage(raw, [this, keeper](const Image*) {
      std::lock_guard lock(mutex_);
      free_.push_back(std::move(*keeper));
    });
  }

 private:
  std::mutex mutex_;
  std::vector<std::shared_ptr<Image>> free_;
};

// Runs `work` on a thread and keeps its first exception for the caller.
class Worker {
 public:
  template <class F>
  explicit Worker(F work)
      : thread_([this, work]() mutable {
          try {
            work();
          } catch (...) {
            error_ = std::current_exception();
          }
        }) {}
  void join() {
    if (thread_.joinable()) thread_.join();
    if (error_) std::rethrow_exception(error_);
  }
  ~Worker() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::exception_ptr error_;
  std::thread thread_;
};

// A consumer's loop over a queue. One that fails closes the queue, so that the renderer's next
// push is refused and the frames stop there, not blocked on a queue nobody empties (a full disk
// hung the video here); the error is rethrown by its Worker's join.
// `start` runs first, on the consumer's thread.
template <class T, class Each, class Start>
auto consume(WorkQueue<T>& queue, Each each, Start start) {
  return [&queue, each, start]() mutable {
    try {
      start();
      while (auto item = queue.pop()) each(*item);
    } catch (...) {
      queue.close();
      throw;
    }
  };
}

fs::path temporary_sibling(const fs::path& target) {
  return target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
}

// Removes a temporary file or folder unless it was moved into place.
struct TemporaryPath {
  fs::path path;
  bool kept = false;
  ~TemporaryPath() {
    std::error_code ignored;
    if (!kept) fs::remove_all(path, ignored);
  }
};

void render_frames_and_video(const World& world, const Record& record, const FrameRecord& frames,
                             const OutputOptions& o, const fs::path& folder, PicturesWritten& written,
                             CancelFlag cancel) {
  // frames are drawn on the CPU (splat_layer.hpp): no OpenGL
  if (written.renderer.empty()) written.renderer = kFrameRenderer;
  const Viewport view(world_extent(world, record), o.width, o.height);

  // the frames folder and the video are built under temporary names
  TemporaryPath frames_dir{temporary_sibling(folder / "frames")};
  TemporaryPath video_file{temporary_sibling(folder / "video.mp4")};
  if (o.frames) fs::create_directories(frames_dir.path);

  // encoding runs beside rendering: one thread for the video, one per core for PNGs
  ImagePool pool;  // before the queues: what a failed encoder left in them goes back here
  std::unique_ptr<VideoEncoder> encoder;
  WorkQueue<SharedImage> video_queue(4);
  WorkQueue<std::pair<std::size_t, SharedImage>> png_queue(8);
  std::vector<std::unique_ptr<Worker>> workers;
  if (o.video) {
    // the encoder opened on its own thread (6–10 ms, x264's threads started) while the first
    // frame is drawn; one that cannot open stops the frames as a failed one does
    workers.push_back(std::make_unique<Worker>(consume(
        video_queue, [&](const SharedImage& image) { encoder->add(*image); },
        [&] { encoder = std::make_unique<VideoEncoder>(video_file.path, o.width, o.height, o.fps); })));
  }
  if (o.frames) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned w = 0; w < cores; ++w)
      workers.push_back(std::make_unique<Worker>(consume(
          png_queue,
          [&](const std::pair<std::size_t, SharedImage>& job) {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%06zu.png", job.first);
            write_png(frames_dir.path / name, *job.second);
          },
          [] {})));
  }

  SplatLayer layer;
  Filmstrip strip(frames.frames(), o.width, o.height);  // the video in print
  // the frame shown and, for trails, the frames of the last trail_seconds: read back from the
  // record's spool one at a time, so memory does not grow with the number of frames
  const SceneOptions scene;
  const bool trails = scene_draws_trails(frames.robots(), scene);
  std::deque<FrameState> recent;
  std::vector<const FrameState*> shown;
  std::exception_ptr failure;
  try {
    for (std::size_t j = 0; j < frames.frames(); ++j) {
      cancel.check();
      cancel.progress(o.video ? "video" : "frames", j, frames.frames());
      // reuse the oldest frame's buffers once it is out of the trails' reach
      const double t = frames.time(j);
      FrameState next;
      while (!trails && !recent.empty()) {
        next = std::move(recent.front());
        recent.pop_front();
      }
      while (!recent.empty() && t - recent.front().time > scene.trail_seconds) {
        next = std::move(recent.front());
        recent.pop_front();
      }
      frames.read(j, next);
      recent.push_back(std::move(next));
      shown.clear();
      for (const FrameState& s : recent) shown.push_back(&s);
      splat_scene(layer, world, shown, view, scene);
      std::shared_ptr<Image> image = pool.take();
      layer.rasterize(colors::background, *image);
      if (o.plots && strip.wants(j)) strip.add(j, t, *image);
      const SharedImage shared = pool.share(std::move(image));
      if (o.video && !video_queue.push(shared)) break;  // the encoder failed: its error follows at join
      if (o.frames && !png_queue.push({j, shared})) break;
    }
  } catch (...) {
    failure = std::current_exception();
  }
  video_queue.close();
  png_queue.close();
  for (auto& w : workers) w->join();  // rethrows an encoder's error
  if (failure) std::rethrow_exception(failure);
  if (encoder) written.encoder = encoder->encoder_name();

  if (o.plots && strip.wants(0)) {  // a figure: not with --no-plots, nor for frames too small to reduce
    Image film = strip.compose();
    film.dpi = o.dpi;
    write_png(folder / "filmstrip.png", film, PngCompression::small);
    written.figures.push_back(folder / "filmstrip.png");
  }
  if (o.video) {
    cancel.progress("video", frames.frames(), frames.frames());
    encoder->finish();
    fs::rename(video_file.path, folder / "video.mp4");
    video_file.kept = true;
    written.video = folder / "video.mp4";
  }
  if (o.frames) {
    fs::remove_all(folder / "frames");
    fs::rename(frames_dir.path, folder / "frames");
    frames_dir.kept = true;
    written.frames = frames.frames();
  }
}

}  // namespace

std::pair<int, int> parse_size(const std::string& text, double dpi) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  // inches (matplotlib's figsize): "3.35x2.2in", each side its inches at the dpi, to an even pixel
  if (text.size() > 2 && text.compare(text.size() - 2, 2, "in") == 0) {
    double wi = 0, hi = 0;
    int used = 0;
    const std::string inches = text.substr(0, text.size() - 2);
    if (std::sscanf(inches.c_str(), "%lf%c%lf%n", &wi, &x, &hi, &used) != 3 || (x != 'x' && x != 'X') ||
        used != static_cast<int>(inches.size()) || !(wi > 0) || !(hi > 0))
      throw std::invalid_argument("--size in inches must look like 3.35x2.2in, got '" + text + "'");
    const auto pixels = [dpi](double in) { return 2 * static_cast<int>(std::lround(in * dpi / 2)); };
    w = pixels(wi), h = pixels(hi);
    if (w < 16 || h < 16 || w > 8192 || h > 8192) {
      std::ostringstream why;
      why << "--size " << text << " is " << w << "x" << h << " pixels at " << dpi
          << " dpi: each side must make from 16 to 8192 pixels";
      throw std::invalid_argument(why.str());
    }
    return {w, h};
  }
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throw std::invalid_argument("--size must look like 1280x720 (pixels) or 3.35x2.2in (inches), got '" + text + "'");
  if (w < 16 || h < 16 || w > 8192 || h > 8192 || w % 2 || h % 2)
    throw std::invalid_argument("--size " + text + ": width and height must be even numbers from 16 to 8192");
  return {w, h};
}

PicturesWritten write_pictures(const World& world, const Record& record, const FrameRecord* frames,
                               const RunResult& result, const OutputOptions& o, const fs::path& folder,
                               CancelFlag cancel) {
  PicturesWritten written;
  if (o.plots) {
    cancel.progress("figures", 0, 1);  // drawing them starts before the first is written
    auto canvas = make_canvas(o.width, o.height);
    written.renderer = canvas->description();
    // laid out at the size the pixels make at 100 dpi (their inches at the dpi asked for), drawn at
    // the pixels asked for
    const double scale = figure_scale(o);
    const FigureScale drawn_finer(scale);
    const auto [width, height] = layout_size(o.width, o.height, scale);
    written.figures = write_figures(all_figures(world, record, result, width, height, o.unwrap_angles), folder,
                                    *canvas, cancel, o.svg, o.dpi, o.pdf);
  }
  if (o.frames || o.video) {
    if (!frames) throw std::logic_error("frames or video asked for without a FrameRecord");
    render_frames_and_video(world, record, *frames, o, folder, written, cancel);
  }
  return written;
}

}  // namespace swarmbox
