// The video's frames: each frame's state spooled to a nameless temporary file, read back one
// frame at a time while the video is drawn (memory flat in the run's length).
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

#include "swarmbox/sim/collision.hpp"
#include "swarmbox/sim/record.hpp"

namespace swarmbox {
namespace {

// a system_error: the machine's failure (a full disk), which a study stops for, not a run's
[[noreturn]] void fail(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}

void write_at(int fd, const std::uint8_t* data, std::size_t size, off_t at) {
  while (size > 0) {
    const ssize_t n = ::pwrite(fd, data, size, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write the video frames' temporary file");
    data += n, at += n, size -= static_cast<std::size_t>(n);
  }
}

void read_at(int fd, void* into, std::size_t size, off_t at) {
  auto* data = static_cast<std::uint8_t*>(into);
  while (size > 0) {
    const ssize_t n = ::pread(fd, data, size, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot read the video frames' temporary file");
    data += n, at += n, size -= static_cast<std::size_t>(n);
  }
}

}  // namespace

FrameRecord::FrameRecord(const World& world, double fps, double speed) : world_(world), robots_(world.robots.size()) {
  // frame j shows t_j = j · speed / fps, for every t_j within the run
  const double frame_dt = speed / fps;
  const double frames = std::floor(world.time.duration / frame_dt + 1e-9) + 1.0;
  // counted in double first: a tiny speed would overflow the integer
  if (!(fps > 0.0) || !(speed > 0.0) || !(frames <= kMaxFrames))
    throw std::invalid_argument("duration × fps / speed gives " + std::to_string(frames) + " frames, more than " +
                                std::to_string(kMaxFrames) + ": lower --fps or raise --speed");
  const auto count = static_cast<std::int64_t>(frames);
  frame_steps_.reserve(static_cast<std::size_t>(count));
  for (std::int64_t j = 0; j < count; ++j) {
    const auto k = static_cast<std::int64_t>(std::llround(static_cast<double>(j) * frame_dt / world.time.dt));
    frame_steps_.push_back(std::min(k, world.time.steps));
  }
  time_.reserve(frame_steps_.size());
  std::string name = (std::filesystem::temp_directory_path() / "swarmbox-frames-XXXXXX").string();
  fd_ = ::mkstemp(name.data());
  if (fd_ < 0) fail("cannot create a temporary file for the video frames in " + name);
  ::unlink(name.c_str());  // nameless from now on: it goes when the descriptor does
}

FrameRecord::~FrameRecord() {
  if (fd_ >= 0) ::close(fd_);
}

void FrameRecord::observe(const State& s, const Controls&) {
  if (!reads_headings(s.step)) return;  // not a frame's step
  const std::vector<std::uint8_t> contact = robots_in_contact(world_, s);
  // the frame's bytes: five float columns, then the contact flags
  const std::size_t n = robots_;
  buffer_.resize(n * kBytesPerRobot);
  std::uint8_t* out = buffer_.data();
  for (const Column* column : {&s.x, &s.y, &s.heading, &s.vx, &s.vy}) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto v = static_cast<float>((*column)[i]);
      std::memcpy(out + i * sizeof(float), &v, sizeof(float));
    }
    out += n * sizeof(float);
  }
  std::memcpy(out, contact.data(), n);
  // several frames may show the same step when frames are closer than dt
  for (; next_ < frame_steps_.size() && frame_steps_[next_] == s.step; ++next_) {
    write_at(fd_, buffer_.data(), buffer_.size(), static_cast<off_t>(time_.size() * buffer_.size()));
    time_.push_back(s.time);
  }
}

void FrameRecord::read(std::size_t frame, FrameState& s) const {
  if (frame >= frames()) throw std::out_of_range("frame " + std::to_string(frame) + " was not recorded");
  const std::size_t n = robots_, bytes = n * kBytesPerRobot;
  s.time = time_[frame];
  std::vector<float>* columns[5] = {&s.x, &s.y, &s.heading, &s.vx, &s.vy};
  const auto start = static_cast<off_t>(frame * bytes);
  for (std::size_t c = 0; c < 5; ++c) {
    columns[c]->resize(n);
    read_at(fd_, columns[c]->data(), n * sizeof(float), start + static_cast<off_t>(c * n * sizeof(float)));
  }
  s.in_contact.resize(n);
  read_at(fd_, s.in_contact.data(), n, start + static_cast<off_t>(5 * n * sizeof(float)));
}

}  // namespace swarmbox
