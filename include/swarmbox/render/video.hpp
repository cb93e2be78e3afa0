#pragma once
// H.264 video in an MP4 container, yuv420p, written with FFmpeg's libraries in-process: plays in
// browsers (the moov atom is moved to the front) and in VLC.
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "swarmbox/render/image.hpp"

namespace swarmbox {

/// No H.264 encoder, a file that cannot be written, an encoder error: a clear message, no crash.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class VideoEncoder {
 public:
  /// width and height must be even (yuv420p).
  VideoEncoder(const std::filesystem::path& file, int width, int height, double fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Adds one frame (RGBA, rows top-down, of the encoder's size).
  void add(const Image& frame);
  /// Flushes the encoder and writes the file's index; the file is complete after this.
  void finish();
  /// The encoder in use, e.g. "libx264".
  const char* encoder_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmbox
