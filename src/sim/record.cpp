#include "swarmbox/sim/record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace swarmbox {
namespace {

// one sample of a quantity for every robot, appended as floats: one loop the compiler vectorises,
// where a push_back per value checked the capacity eight times a robot; the series grow unfilled,
// so each value is written once (filled with zeros first, it was written twice)
template <class Values>
void append(Record::Series& series, const Values& values, std::size_t robots) {
  const std::size_t at = series.size();
  series.resize(at + robots);
  float* out = series.data() + at;
  for (std::size_t i = 0; i < robots; ++i) out[i] = static_cast<float>(values[i]);
}

}  // namespace

Record::Record(const World& world, std::size_t max_samples, std::size_t budget)
    : robots_(world.robots.size()), last_step_(world.time.steps) {
  const std::size_t samples = std::clamp<std::size_t>(budget / std::max<std::size_t>(1, robots_), 2, max_samples);
  stride_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(static_cast<double>(world.time.steps) /
                                                                          static_cast<double>(samples - 1))));
  // the whole series up front: growing it step by step copied it over and over
  const auto recorded = static_cast<std::size_t>(world.time.steps / stride_) + 2;
  time.reserve(recorded);
  for (Series* series : {&x, &y, &heading, &speed, &vx, &vy, &ux, &uy}) series->reserve(recorded * robots_);
}

Record::Record(std::size_t robots) : robots_(robots), stride_(1), last_step_(0) {}

void Record::observe(const State& s, const Controls& u) {
  if (!samples_at(s.step)) return;
  time.push_back(s.time);
  append(x, s.x, robots_), append(y, s.y, robots_);
  append(heading, s.heading, robots_), append(speed, s.speed, robots_);
  append(vx, s.vx, robots_), append(vy, s.vy, robots_);
  append(ux, u.ux, robots_), append(uy, u.uy, robots_);
}

}  // namespace swarmbox
