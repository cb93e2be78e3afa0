#include "swarmbox/io/output_options.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace swarmbox {

std::int64_t csv_stride(const World& world, std::int64_t every) {
  if (every < 0) throw std::invalid_argument("every must be ≥ 1 (or 0 for the default), got " + std::to_string(every));
  if (every > 0) return every;
  // a swarm's every step would be gigabytes of text: thin it to stay under kMaxCsvRows rows
  const auto robots = static_cast<std::int64_t>(world.robots.size());
  return std::max<std::int64_t>(1, (robots * (world.time.steps + 1) + kMaxCsvRows - 1) / kMaxCsvRows);
}

}  // namespace swarmbox
