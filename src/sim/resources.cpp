#include "swarmbox/sim/resources.hpp"

#include <atomic>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace swarmbox {
namespace {

std::atomic<double> g_limit{0.0};

double system_available() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kilobytes = 0.0;
  std::string unit;
  while (meminfo >> key >> kilobytes >> unit)
    if (key == "MemAvailable:") return kilobytes * 1024.0;
  return INFINITY;  // unknown: no limit
}

}  // namespace

double memory_limit() {
  const double set = g_limit.load();
  return set > 0.0 ? set : system_available();
}

void set_memory_limit(double bytes) {
  g_limit.store(bytes);
}

ResourceEstimate estimate_run(const World& world, const OutputOptions* outputs) {
  ResourceEstimate e;
  const auto n = static_cast<double>(world.robots.size());
  e.robots_memory = n * (kRunBytesPerRobot + (world.physics == Physics::box2d ? kBox2DBytesPerRobot : 0.0));
  e.memory = 50e6 + e.robots_memory;  // the program itself, fonts, GL
  if (outputs) {
    // figures keep at most 4 million robot-samples of 32 bytes
    e.memory += std::min(n * 2000.0, 4e6) * 32.0;
    if (outputs->frames || outputs->video) {
      e.frames = std::floor(world.time.duration * outputs->fps / outputs->speed + 1e-9) + 1.0;
      // the frames' states are spooled to a temporary file (FrameRecord): in memory stay each
      // frame's step and time, the frames a picture's trails reach back over (3 s, only up to
      // 2,000 robots), a frame on its way in and out, and the picture buffers
      const double window = n <= 2000 ? 3.0 * outputs->fps + 2.0 : 2.0;
      e.frames_memory = e.frames * kFrameBytesPerFrame + window * n * kFrameBytesPerRobot +
                        16.0 * outputs->width * outputs->height * 4.0;
      e.memory += e.frames_memory;
    }
    const double steps = static_cast<double>(world.time.steps) + 1.0;
    const double every = static_cast<double>(csv_stride(world, outputs->every));
    e.trajectory_bytes = std::ceil(steps / every) * n *
                         ((outputs->csv ? kCsvBytesPerRow : 0.0) + (outputs->hdf5 ? kHdf5BytesPerRow : 0.0));
  }
  return e;
}

void check_resources(const World& world, const OutputOptions* outputs) {
  const ResourceEstimate e = estimate_run(world, outputs);
  const double limit = memory_limit();
  if (e.memory <= limit) return;
  std::ostringstream msg;
  msg << "this run needs about " << human_bytes(e.memory) << " of memory, more than the " << human_bytes(limit)
      << " available: " << world.robots.size() << " robots take " << human_bytes(e.robots_memory);
  if (e.frames_memory > 0.0)
    msg << ", and " << e.frames << " video frames (duration × fps / speed) take " << human_bytes(e.frames_memory)
        << " (fewer frames: lower --fps, raise --speed or shorten time.duration)";
  msg << "; fewer robots, or --max-memory if the machine has more to give";
  throw std::invalid_argument(msg.str());
}

std::string human_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) bytes /= 1000.0, ++u;
  std::ostringstream out;
  out.precision(bytes < 10.0 ? 2 : 3);
  out << bytes << " " << units[u];
  return out.str();
}

double parse_bytes(const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    throw std::invalid_argument("--max-memory must look like 2G, 500M or 4096, got '" + text + "'");
  }
  std::string unit = text.substr(used);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (!unit.empty() && unit.back() == 'B') unit.pop_back();
  const double scale = unit.empty()  ? 1.0
                       : unit == "K" ? 1e3
                       : unit == "M" ? 1e6
                       : unit == "G" ? 1e9
                       : unit == "T" ? 1e12
                                     : -1.0;
  if (scale < 0.0 || !(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument("--max-memory must look like 2G, 500M or 4096, got '" + text + "'");
  // a limit no machine has is no limit: the check it stands for would be switched off unsaid
  if (value * scale > 1e18)
    throw std::invalid_argument("--max-memory " + text + " is more than any machine has (1,000,000 T at most)");
  return value * scale;
}

}  // namespace swarmbox
