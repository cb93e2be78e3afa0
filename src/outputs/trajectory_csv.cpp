#include "swarmbox/outputs/trajectory_csv.hpp"

#include <charconv>

#include "swarmbox/sim/parallel.hpp"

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
  if (!reads_headings(s.step)) return;  // not a written step
  // "step,t," is the same on every row of the step: written once
  std::string prefix;
  append_integer(prefix, s.step);
  prefix += ',';
  append_rounded(prefix, s.time, 12);
  prefix += ',';
  auto rows = [&](std::string& out, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) {
      out += prefix;
      append_integer(out, static_cast<std::int64_t>(i));
      for (double v : {s.x[i], s.y[i], s.heading[i], s.speed[i], s.vx[i], s.vy[i], u.ux[i], u.uy[i]}) {
        out += ',';
        append_number(out, v);
      }
      out += '\n';
    }
  };
  if (s.size() < kParallelFrom) {
    rows(buffer_, 0, s.size());
  } else {
    // robots in consecutive blocks on the workers, joined in order: the same bytes
    parts_.resize(worker_threads());
    const std::size_t n = s.size(), count = parts_.size();
    run_chunks(count, [&](std::size_t c) {
      parts_[c].value.clear();
      rows(parts_[c].value, n * c / count, n * (c + 1) / count);
    });
    flush();  // the parts go to the stream as they are, without another copy
    for (const auto& part : parts_) out_.write(part.value.data(), static_cast<std::streamsize>(part.value.size()));
  }
  if (buffer_.size() > kFlushBytes) flush();
}

void TrajectoryCsvWriter::flush() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
}

}  // namespace swarmbox
