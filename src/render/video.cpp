#include "swarmbox/render/video.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <string>

namespace swarmbox {
namespace {

std::string av_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, text, sizeof text);
  return text;
}

constexpr int kEncoderThreads = 4;

void check(int code, const char* what) {
  if (code < 0) throw VideoError(std::string(what) + ": " + av_message(code));
}

}  // namespace

struct VideoEncoder::Impl {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  int width = 0, height = 0;
  std::int64_t next_pts = 0;
  bool finished = false;

  ~Impl() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format && format->pb) avio_closep(&format->pb);
    avformat_free_context(format);
  }

  // moves every packet the encoder has ready into the file
  void drain() {
    while (true) {
      const int code = avcodec_receive_packet(codec, packet);
      if (code == AVERROR(EAGAIN) || code == AVERROR_EOF) return;
      check(code, "H.264 encoding failed");
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "writing the video failed");
    }
  }
};

VideoEncoder::VideoEncoder(const std::filesystem::path& file, int width, int height, double fps)
    : impl_(std::make_unique<Impl>()) {
  if (width % 2 || height % 2) throw VideoError("video size must be even in both dimensions (yuv420p)");
  Impl& v = *impl_;
  v.width = width;
  v.height = height;
  av_log_set_level(AV_LOG_ERROR);
  const std::string path = file.string();
  check(avformat_alloc_output_context2(&v.format, nullptr, "mp4", path.c_str()), "cannot set up an MP4 file");

  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (!h264) h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!h264) throw VideoError("no H.264 encoder in this FFmpeg build (Debian's libavcodec59 includes libx264)");

  v.stream = avformat_new_stream(v.format, nullptr);
  v.codec = avcodec_alloc_context3(h264);
  if (!v.stream || !v.codec) throw VideoError("out of memory setting up the video encoder");
  const AVRational rate = av_d2q(fps, 100000);
  v.codec->width = width;
  v.codec->height = height;
  v.codec->framerate = rate;
  v.codec->time_base = av_inv_q(rate);
  v.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  v.codec->gop_size = std::max(1, static_cast<int>(2 * fps));
  v.codec->color_range = AVCOL_RANGE_MPEG;
  v.codec->colorspace = AVCOL_SPC_SMPTE170M;  // what swscale's default matrix produces
  v.codec->color_primaries = AVCOL_PRI_SMPTE170M;
  v.codec->color_trc = AVCOL_TRC_SMPTE170M;
  if (v.format->oformat->flags & AVFMT_GLOBALHEADER) v.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  // x264: fast encoding at good quality for flat-coloured pictures; "high" profile plays everywhere
  av_opt_set(v.codec->priv_data, "preset", "superfast", 0);
  av_opt_set(v.codec->priv_data, "crf", "23", 0);
  av_opt_set(v.codec->priv_data, "profile", "high", 0);
  // x264's frame threads: a fixed number, not the machine's, since the stream depends on it (the
  // same count gives the same bytes); 4 keeps a many-core machine's encoder ahead of the drawing
  v.codec->thread_count = kEncoderThreads;
  v.codec->thread_type = FF_THREAD_FRAME;
  // x264's lookahead in the encoding calls, not a thread of its own with frames buffered for it:
  // the same bytes (the reference worlds' videos compared), fewer frames held, each of them fresh
  // pages to fault in, and fewer for the last frame to wait behind
  av_opt_set(v.codec->priv_data, "x264-params", "sync-lookahead=0", 0);
  check(avcodec_open2(v.codec, h264, nullptr), "cannot open the H.264 encoder");
  check(avcodec_parameters_from_context(v.stream->codecpar, v.codec), "cannot configure the video stream");
  v.stream->time_base = v.codec->time_base;
  v.stream->avg_frame_rate = rate;

  check(avio_open(&v.format->pb, path.c_str(), AVIO_FLAG_WRITE), ("cannot write " + path).c_str());
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);  // index first: browsers start playing at once
  const int header = avformat_write_header(v.format, &options);
  av_dict_free(&options);
  check(header, "cannot write the MP4 header");

  v.frame = av_frame_alloc();
  v.packet = av_packet_alloc();
  v.frame->format = AV_PIX_FMT_YUV420P;
  v.frame->width = width;
  v.frame->height = height;
  check(av_frame_get_buffer(v.frame, 0), "cannot allocate a video frame");
  v.scaler = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                            nullptr, nullptr);
  if (!v.scaler) throw VideoError("cannot set up RGBA to yuv420p conversion");
}

VideoEncoder::~VideoEncoder() = default;

const char* VideoEncoder::encoder_name() const {
  return impl_->codec->codec->name;
}

void VideoEncoder::add(const Image& image) {
  Impl& v = *impl_;
  if (image.width != v.width || image.height != v.height) throw VideoError("frame size differs from the video's");
  check(av_frame_make_writable(v.frame), "cannot write a video frame");
  const std::uint8_t* source[1] = {image.rgba.data()};
  const int stride[1] = {image.width * 4};
  sws_scale(v.scaler, source, stride, 0, image.height, v.frame->data, v.frame->linesize);
  v.frame->pts = v.next_pts++;
  check(avcodec_send_frame(v.codec, v.frame), "H.264 encoding failed");
  v.drain();
}

void VideoEncoder::finish() {
  Impl& v = *impl_;
  if (v.finished) return;
  v.finished = true;
  check(avcodec_send_frame(v.codec, nullptr), "H.264 encoding failed");
  v.drain();
  check(av_write_trailer(v.format), "cannot finish the MP4 file");
  check(avio_closep(&v.format->pb), "cannot close the video file");
}

}  // namespace swarmbox
