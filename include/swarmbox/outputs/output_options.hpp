#pragma once
// What a run is asked to write: the trajectory's stride, the figures, frames and video.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "swarmbox/world.hpp"

namespace swarmbox {

/// Rows of trajectory.csv a run writes unless told otherwise (about 1 GB of text).
inline constexpr std::int64_t kMaxCsvRows = 10'000'000;

/// The frame rates frames and video take: the encoder's time base is 1/fps in whole numbers up to
/// 100,000, and no player shows more than 240.
inline constexpr double kMinFps = 0.001, kMaxFps = 240.0;

struct OutputOptions {
  /// trajectory.csv keeps every K-th step and always the last; 0: every step, unless that passes
  /// kMaxCsvRows rows (then the smallest K that does not)
  std::int64_t every = 0;
  bool csv = true;                 ///< trajectory.csv (text, one row per robot per recorded step)
  bool hdf5 = false;               ///< trajectory.h5 (arrays, compressed: trajectory_hdf5.hpp)
  bool plots = true;               ///< trajectories.png, positions.png, velocities.png and the controller's own
  bool svg = false;                ///< each figure also as NAME.svg beside NAME.png
  bool pdf = false;                ///< each figure also as NAME.pdf (vector, for papers)
  bool frames = false;             ///< frames/frame_NNNNNN.png
  bool video = false;              ///< video.mp4 (H.264)
  double fps = 30.0;               ///< frames per video second, kMinFps to kMaxFps
  double speed = 1.0;              ///< simulated seconds per video second
  int width = 1280, height = 720;  ///< pixels, of figures, frames and video (even numbers)
  bool unwrap_angles = false;      ///< figures plot headings unwrapped rather than in (−π, π]
  /// The figures' resolution: width/dpi inches wide, text and lines at their size in points
  /// whatever the pixels (matplotlib's model; 100 is its default). The PNGs say it (pHYs).
  double dpi = 100.0;
  double font_scale = 1.0;  ///< text, lines and markers this much larger (the figure's layout too)
};

/// The type sizes of a figure's context, as seaborn's contexts set them, against notebook's (the
/// default: tick labels 13 px at 100 dpi, 9.4 pt): "paper" prints tick labels, legends and notes at
/// 7 pt and axis titles at 8 (journals' 6–9 pt), "talk" at 1.5 times notebook's. Throws
/// std::invalid_argument naming the contexts for any other word.
double context_scale(const std::string& context);

/// The figures' layout scale, dpi/100 · font_scale; throws std::invalid_argument when a scale above
/// 1 would lay a figure of width × height pixels out under 320 × 180 (its text would not fit).
double figure_scale(int width, int height, double dpi, double font_scale);
double figure_scale(const OutputOptions& o);
/// The size a figure of width × height pixels is laid out at, under that scale (its size at 100 dpi).
std::pair<int, int> layout_size(int width, int height, double scale);

/// Sets o.csv and o.hdf5 from "csv", "hdf5" or "csv,hdf5" (--format); throws std::invalid_argument
/// naming the formats there are.
void set_trajectory_formats(OutputOptions& o, const std::string& formats);

/// The K trajectory.csv uses for `every` (0 resolves as documented above).
std::int64_t csv_stride(const World& world, std::int64_t every);

/// A line telling the user that trajectory.csv is thinned, when `every` = 0 resolves to K > 1;
/// empty otherwise.
std::string csv_stride_note(const World& world, std::int64_t every);

struct PicturesWritten {
  std::vector<std::filesystem::path> figures;
  std::size_t frames = 0;
  std::filesystem::path video;
  std::string renderer, encoder;
};

}  // namespace swarmbox
