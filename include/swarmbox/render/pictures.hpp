#pragma once
// Everything a run draws: the figures, the frames and the video, each written atomically (the
// frames folder appears whole, when the last frame is written).
#include <filesystem>
#include <string>
#include <vector>

#include "swarmbox/cancel.hpp"
#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/sim/record.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Draws what the options ask for into the folder. `frames` must come from a FrameRecord observed
/// over the same run when options.frames or options.video is set.
/// Stops with RunCancelled between figures and between frames when `cancel` is raised.
PicturesWritten write_pictures(const World& world, const Record& record, const FrameRecord* frames,
                               const RunResult& result, const OutputOptions& options,
                               const std::filesystem::path& folder, CancelFlag cancel = {});

/// Parses "WxH" in pixels, or "WxHin" in inches (matplotlib's figsize), which makes each side its
/// inches × `dpi` pixels, rounded to an even number; throws std::invalid_argument unless both are
/// even numbers from 16 to 8192.
std::pair<int, int> parse_size(const std::string& text, double dpi = 100.0);

}  // namespace swarmbox
