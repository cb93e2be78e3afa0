// The figures, frames and video a run writes: every figure for every lab world is a real picture of
// the asked size, and the video decodes with the expected frame count, size and codec.
#include <doctest/doctest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <set>

#include "support.hpp"
#include "swarmbox/render/image.hpp"
#include "swarmbox/render/pictures.hpp"
#include "swarmbox/sim/record.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;
namespace fs = std::filesystem;

namespace {

struct Probe {
  std::string codec;
  int width = 0, height = 0;
  std::int64_t frames = 0;
  double duration = 0;
};

// Decodes the whole file, counting frames.
Probe probe_video(const fs::path& file) {
  Probe p;
  AVFormatContext* format = nullptr;
  REQUIRE(avformat_open_input(&format, file.string().c_str(), nullptr, nullptr) == 0);
  REQUIRE(avformat_find_stream_info(format, nullptr) >= 0);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  REQUIRE(index >= 0);
  const AVCodecParameters* par = format->streams[index]->codecpar;
  p.codec = avcodec_get_name(par->codec_id);
  p.width = par->width;
  p.height = par->height;
  p.duration = static_cast<double>(format->duration) / AV_TIME_BASE;
  const AVCodec* decoder = avcodec_find_decoder(par->codec_id);
  REQUIRE(decoder);
  AVCodecContext* ctx = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(ctx, par);
  REQUIRE(avcodec_open2(ctx, decoder, nullptr) == 0);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) ++p.frames;
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index && avcodec_send_packet(ctx, packet) == 0) receive();
    av_packet_unref(packet);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&ctx);
  avformat_close_input(&format);
  return p;
}

std::size_t distinct_colors(const Image& image) {
  std::set<std::uint32_t> seen;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4 * 7)
    seen.insert(image.rgba[i] | image.rgba[i + 1] << 8 | image.rgba[i + 2] << 16);
  return seen.size();
}

// Pixels of the axes' colour: spines, ticks.
std::size_t axis_pixels(const Image& image) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.at(x, y) == colors::axis;
  return n;
}

}  // namespace

TEST_CASE("every figure of every lab world is a non-blank PNG of the asked size") {
  ScratchFolder dir("figures");
  std::vector<std::string> worlds = kContactFreeNavigationWorlds;
  worlds.push_back("collision_no_repulsion.yaml");
  for (const std::string& file : worlds) {
    CAPTURE(file);
    const World world = lab_world(file);
    Record record(world);
    RunOptions options;
    options.observers.push_back(&record);
    const RunResult result = simulate(world, options);
    OutputOptions o;
    o.width = 960;
    o.height = 540;
    const fs::path out = dir.path() / fs::path(file).stem();
    fs::create_directories(out);
    const PicturesWritten written = write_pictures(world, record, nullptr, result, o, out);
    REQUIRE(written.figures.size() == 4);
    for (const fs::path& png : written.figures) {
      CAPTURE(png.filename().string());
      const Image image = read_png(png);
      CHECK(image.width == 960);
      CHECK(image.height == 540);
      CHECK(distinct_colors(image) > 20);
      CHECK(axis_pixels(image) > 1000);
    }
  }
}

TEST_CASE("the video decodes with the expected frame count size and codec") {
  ScratchFolder dir("video");
  const World world = lab_world("unicycle_point_obstacle.yaml", {parse_override("time.duration=4")});
  Record record(world);
  FrameRecord frames(world, 25.0, 2.0);  // 4 s at 2× speed: 2 s of video, 51 frames with t = 0 and t = 4
  RunOptions options;
  options.observers = {&record, &frames};
  const RunResult result = simulate(world, options);
  OutputOptions o;
  o.plots = false;
  o.video = true;
  o.frames = true;
  o.width = 640;
  o.height = 360;
  o.fps = 25.0;
  o.speed = 2.0;
  const PicturesWritten written = write_pictures(world, record, &frames, result, o, dir.path());
  CHECK(written.frames == 51);
  REQUIRE(fs::exists(dir.path() / "video.mp4"));
  const Probe p = probe_video(dir.path() / "video.mp4");
  CHECK(p.codec == "h264");
  CHECK(p.width == 640);
  CHECK(p.height == 360);
  CHECK(p.frames == 51);
  CHECK(p.duration == doctest::Approx(51 / 25.0).epsilon(0.05));
  // the frames folder holds exactly the frames, and nothing temporary is left
  std::size_t pngs = 0;
  for (const auto& entry : fs::directory_iterator(dir.path() / "frames")) pngs += entry.path().extension() == ".png";
  CHECK(pngs == 51);
  CHECK(read_png(dir.path() / "frames" / "frame_000050.png").width == 640);
  for (const auto& entry : fs::directory_iterator(dir.path()))
    CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
}
