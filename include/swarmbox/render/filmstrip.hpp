#pragma once
// The video in print: six frames, evenly spaced in time from the first to the last, in a 3 × 2
// grid with their times (filmstrip.png), kept while the video or the frames are drawn.
#include <cstddef>
#include <vector>

#include "swarmbox/render/image.hpp"

namespace swarmbox {

class Filmstrip {
 public:
  /// For a run of `frame_count` frames of width × height pixels; the strip is `width` wide.
  Filmstrip(std::size_t frame_count, int width, int height);
  /// Whether frame j is one of the strip's.
  bool wants(std::size_t j) const;
  /// Keeps frame j (a reduced copy), shown at time t [s].
  void add(std::size_t j, double t, const Image& frame);
  /// The strip: the frames kept, in order, each under its time.
  Image compose() const;

  static constexpr std::size_t kFrames = 6;

 private:
  struct Kept {
    double time;
    Image thumbnail;
  };
  std::vector<std::size_t> chosen_;
  std::vector<Kept> kept_;
  int width_, thumb_width_, thumb_height_;
};

}  // namespace swarmbox
