#pragma once
// Everything a run draws: the figures, the frames and the video, each written atomically (the
// frames folder appears whole, when the last frame is written).
#include <filesystem>
#include <string>
#include <vector>

#include "swarmbox/sim/record.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

struct PictureOptions {
  bool plots = true;
  bool frames = false;
  bool video = false;
  int width = 1280, height = 720;  ///< pixels, of figures, frames and video
  double fps = 30.0;               ///< frames per video second
  double speed = 1.0;              ///< simulated seconds per video second
};

struct PicturesWritten {
  std::vector<std::filesystem::path> figures;
  std::size_t frames = 0;
  std::filesystem::path video;
  std::string renderer, encoder;
};

/// Draws what the options ask for into the folder. `frames` must come from a FrameRecord observed
/// over the same run when options.frames or options.video is set.
PicturesWritten write_pictures(const World& world, const Record& record, const FrameRecord* frames,
                               const RunResult& result, const PictureOptions& options,
                               const std::filesystem::path& folder);

/// Parses "WxH"; throws std::invalid_argument unless both are even numbers from 16 to 8192.
std::pair<int, int> parse_size(const std::string& text);

}  // namespace swarmbox
