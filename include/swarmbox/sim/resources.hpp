#pragma once
// What a run will need, estimated before anything is allocated, from costs per robot and per frame
// measured on the program itself: a world that cannot run here is refused up front, with the key
// to change, instead of ending in an out-of-memory kill hours later.
#include <string>

#include "swarmbox/outputs/output_options.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// A running robot's memory: state, network lists, collision grid, metrics and its share of the
/// summary (measured: 100,000 flocking robots, 0.1 s, euler, no pictures: 545 MB).
inline constexpr double kRunBytesPerRobot = 5000.0;
/// A Box2D body and its broad-phase proxy, beyond that (measured: +48 MB for 100,000 bodies).
inline constexpr double kBox2DBytesPerRobot = 500.0;
/// One robot in one video frame (FrameRecord: x, y, heading, vx, vy as floats, a contact flag),
/// in the temporary file the frames are spooled to, and in memory while a frame is drawn.
inline constexpr double kFrameBytesPerRobot = 21.0;
/// What stays in memory per frame however many robots: its step and its time.
inline constexpr double kFrameBytesPerFrame = 16.0;
/// One trajectory.csv row, on disk (typical: eleven numbers in shortest form).
inline constexpr double kCsvBytesPerRow = 120.0;
/// One robot-step in trajectory.h5 (nine float64 numbers, shuffled and deflated: about 60% of 72).
inline constexpr double kHdf5BytesPerRow = 45.0;

/// The memory a run may use: what the system reports available (MemAvailable), unless set.
double memory_limit();
/// Sets it for this process (swarmbox --max-memory); 0 restores the system's figure.
void set_memory_limit(double bytes);

struct ResourceEstimate {
  double memory = 0.0;            ///< peak bytes
  double robots_memory = 0.0;     ///< of which the robots'
  double frames_memory = 0.0;     ///< of which the video frames' (their states are spooled to disk)
  double frames = 0.0;            ///< frames to be drawn (0 without frames or video)
  double trajectory_bytes = 0.0;  ///< trajectory.csv and trajectory.h5 on disk
};

/// The run's needs: with `outputs`, what recording them adds.
ResourceEstimate estimate_run(const World& world, const OutputOptions* outputs);

/// Throws std::invalid_argument when the estimate exceeds memory_limit(), naming the figures and
/// what to change.
void check_resources(const World& world, const OutputOptions* outputs);

/// "1.5 GB", "230 MB", "12 kB".
std::string human_bytes(double bytes);

/// Parses "2G", "500M", "1.5GB", "4096" (bytes); throws std::invalid_argument.
double parse_bytes(const std::string& text);

}  // namespace swarmbox
