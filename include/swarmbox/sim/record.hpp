#pragma once
// What a run remembers for its pictures: a decimated time series of every robot (for the figures)
// and the states at the video's frame times (for frames and video). Both stay within a memory
// budget however many robots and steps there are.
#include <cstdint>
#include <vector>

#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Per-robot time series at evenly spaced steps (the first and last always included), stored as
/// floats: pictures need no more.
class Record final : public StepObserver {
 public:
  /// At most `max_samples` samples per robot, and at most `budget` robot-samples in all.
  explicit Record(const World& world, std::size_t max_samples = 2000, std::size_t budget = 4'000'000);
  /// Keeps every state it observes, for series read back from a run's trajectory.csv.
  explicit Record(std::size_t robots);
  void observe(const State& state, const Controls& u) override;

  std::size_t robots() const { return robots_; }
  std::size_t samples() const { return time.size(); }
  std::size_t at(std::size_t sample, std::size_t robot) const { return sample * robots_ + robot; }

  std::vector<double> time;
  std::vector<float> x, y, heading, speed, vx, vy, ux, uy;  ///< [sample · robots + robot]

 private:
  std::size_t robots_;
  std::int64_t stride_, last_step_;
};

/// The state at each video frame's time: frame j shows t_j = j · speed / fps, the nearest step.
class FrameRecord final : public StepObserver {
 public:
  /// Frames a run may ask for (about 9 hours of video at 30 frames/s).
  static constexpr double kMaxFrames = 1e6;
  /// Throws std::invalid_argument for more frames than kMaxFrames, or fps or speed not > 0.
  FrameRecord(const World& world, double fps, double speed);
  void observe(const State& state, const Controls& u) override;

  std::size_t robots() const { return robots_; }
  std::size_t frames() const { return time.size(); }
  std::size_t at(std::size_t frame, std::size_t robot) const { return frame * robots_ + robot; }

  std::vector<double> time;
  std::vector<float> x, y, heading, vx, vy;  ///< [frame · robots + robot]
  std::vector<std::uint8_t> in_contact;      ///< 1 where the robot touches something at that frame

 private:
  const World& world_;
  std::size_t robots_;
  std::vector<std::int64_t> frame_steps_;  // the step each frame shows, ascending
  std::size_t next_ = 0;
};

}  // namespace swarmbox
