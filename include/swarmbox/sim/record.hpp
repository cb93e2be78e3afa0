#pragma once
// What a run remembers for its pictures: a decimated time series of every robot (for the figures)
// and the states at the video's frame times (for frames and video). Both stay within a memory
// budget however many robots and steps there are.
#include <cstdint>
#include <optional>
#include <vector>

#include "swarmbox/sim/huge_pages.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Per-robot time series at evenly spaced steps (the first and last always included), stored as
/// floats: pictures need no more.
///
/// Headings are a series only where a figure draws them over time, a world of robots that all have
/// one (unicycles); elsewhere the figures draw a robot's heading at its start and its end only, and
/// a series of them cost an atan2 per robot per sample (the integrators' headings are worked out
/// only where read: PendingHeadings) and a fifth of the record's memory.
class Record final : public StepObserver {
 public:
  /// Below this speed [m/s] a robot counts as at rest: its heading is held.
  static constexpr double kRestSpeed = 1e-3;

  /// At most `max_samples` samples per robot, and at most `budget` robot-samples in all.
  explicit Record(const World& world, std::size_t max_samples = 2000, std::size_t budget = 4'000'000);
  /// Keeps every state it observes, headings and speeds as series, for series read back from a
  /// run's trajectory file.
  explicit Record(std::size_t robots);
  void observe(const State& state, const Controls& u) override;
  bool reads_headings(std::int64_t step) const override {
    return samples_at(step) && (heading_series() || time.empty());
  }

  std::size_t robots() const { return robots_; }
  std::size_t samples() const { return time.size(); }
  std::size_t at(std::size_t sample, std::size_t robot) const { return sample * robots_ + robot; }
  /// Whether `heading` and `speed` hold series (else they are empty).
  bool heading_series() const { return !held_; }
  /// A robot's heading at the first sample.
  double start_heading(std::size_t robot) const;
  /// A robot's heading at the last sample it moved (|v| ≥ kRestSpeed; the first sample's if it
  /// never did), not unwrapped: where it faced when it came to rest.
  double end_heading(std::size_t robot) const;

  /// One quantity's samples, robot by robot ([sample · robots + robot]), in huge pages.
  using Series = std::vector<float, HugePageAllocatorNoFill<float>>;
  std::vector<double> time;
  Series x, y, heading, speed, vx, vy;

 private:
  // without a heading series: each robot's heading at the first sample and where it last moved
  struct Held {
    std::vector<float> start, end;         // end: a heading model's own heading
    std::vector<double> vx, vy;            // an integrator's last moving velocity: its heading
    std::vector<std::uint8_t> by_velocity; // 1 once an integrator moved after the first sample
    std::vector<std::uint8_t> has_heading; // a unicycle's heading is its state, never pending
    bool integrators_only;                 // no member initialiser: optional<Held> in an incomplete Record
  };
  void hold(const State& s);
  void populate_ahead(std::size_t floats);
  bool samples_at(std::int64_t step) const { return step % stride_ == 0 || step == last_step_; }
  std::size_t robots_;
  std::int64_t stride_, last_step_;
  std::optional<Held> held_;
  std::size_t reserved_ = 0, populated_ = 0;  // floats per series reserved up front, backed so far
};

/// One video frame's state, as FrameRecord reads it back.
struct FrameState {
  double time = 0.0;
  std::vector<float> x, y, heading, vx, vy;
  std::vector<std::uint8_t> in_contact;  ///< 1 where the robot touches something at that frame
};

/// The state at each video frame's time: frame j shows t_j = j · speed / fps, the nearest step.
/// Frames are spooled to a nameless temporary file as the run goes (21 bytes per robot per frame
/// on disk) and read back one at a time: memory does not grow with the number of frames (only
/// their times stay, 8 bytes each).
class FrameRecord final : public StepObserver {
 public:
  /// Frames a run may ask for (about 9 hours of video at 30 frames/s).
  static constexpr double kMaxFrames = 1e6;
  /// Bytes of the spool per robot per frame: x, y, heading, vx, vy as floats and a contact flag.
  static constexpr std::size_t kBytesPerRobot = 5 * sizeof(float) + 1;
  /// Throws std::invalid_argument for more frames than kMaxFrames, or fps or speed not > 0.
  FrameRecord(const World& world, double fps, double speed);
  ~FrameRecord() override;
  FrameRecord(const FrameRecord&) = delete;
  FrameRecord& operator=(const FrameRecord&) = delete;
  void observe(const State& state, const Controls& u) override;
  bool reads_headings(std::int64_t step) const override {
    return next_ < frame_steps_.size() && frame_steps_[next_] == step;
  }

  std::size_t robots() const { return robots_; }
  /// Frames recorded so far.
  std::size_t frames() const { return time_.size(); }
  double time(std::size_t frame) const { return time_.at(frame); }
  /// Reads frame `frame` (< frames()) back into `out`; safe to call from several threads.
  void read(std::size_t frame, FrameState& out) const;
  FrameState read(std::size_t frame) const {
    FrameState s;
    read(frame, s);
    return s;
  }
  /// Heap bytes held (one frame's buffer, each frame's step and time), for tests of the bound.
  std::size_t memory_bytes() const {
    return buffer_.capacity() + time_.capacity() * sizeof(double) + frame_steps_.capacity() * sizeof(std::int64_t);
  }

 private:
  const World& world_;
  std::size_t robots_;
  std::vector<std::int64_t> frame_steps_;  // the step each frame shows, ascending
  std::size_t next_ = 0;
  std::vector<double> time_;
  std::vector<std::uint8_t> buffer_;  // one frame's bytes on their way to the spool
  int fd_ = -1;
};

}  // namespace swarmbox
