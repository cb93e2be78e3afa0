#include "swarmbox/io/trajectory_csv.hpp"

#include <charconv>

namespace swarmbox {

void append_number(std::string& out, double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

namespace {

void append_rounded(std::string& out, double value, int digits) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value, std::chars_format::general, digits);
  out.append(text, result.ptr);
}

void append_integer(std::string& out, std::int64_t value) {
  char text[24];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

constexpr std::size_t kFlushBytes = 1 << 20;

}  // namespace

TrajectoryCsvWriter::TrajectoryCsvWriter(std::ostream& out, std::int64_t every, std::int64_t last_step)
    : out_(out), every_(every), last_step_(last_step) {
  buffer_ = kTrajectoryHeader;
  buffer_ += '\n';
}

void TrajectoryCsvWriter::observe(const State& s, const Controls& u) {
  if (s.step % every_ != 0 && s.step != last_step_) return;
  for (std::size_t i = 0; i < s.size(); ++i) {
    append_integer(buffer_, s.step);
    buffer_ += ',';
    append_rounded(buffer_, s.time, 12);
    buffer_ += ',';
    append_integer(buffer_, static_cast<std::int64_t>(i));
    for (double v : {s.x[i], s.y[i], s.heading[i], s.speed[i], s.vx[i], s.vy[i], u.ux[i], u.uy[i]}) {
      buffer_ += ',';
      append_number(buffer_, v);
    }
    buffer_ += '\n';
  }
  if (buffer_.size() > kFlushBytes) flush();
}

void TrajectoryCsvWriter::flush() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
}

}  // namespace swarmbox
