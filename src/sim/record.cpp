#include "swarmbox/sim/record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace swarmbox {
namespace {

// one sample of a quantity for every robot, as floats: one loop the compiler vectorises, where a
// push_back per value checked the capacity eight times a robot
template <class Values>
void fill(float* out, const Values& values, std::size_t robots) {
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
  // the series grow unfilled: each sample is written once (filled with zeros first, it was
  // written twice; split over the workers, their first touches of the same huge pages queued
  // behind each other and a 100,000-robot run took longer)
  const std::size_t at = x.size();
  for (Series* series : {&x, &y, &heading, &speed, &vx, &vy, &ux, &uy}) series->resize(at + robots_);
  fill(x.data() + at, s.x, robots_), fill(y.data() + at, s.y, robots_);
  fill(heading.data() + at, s.heading, robots_), fill(speed.data() + at, s.speed, robots_);
  fill(vx.data() + at, s.vx, robots_), fill(vy.data() + at, s.vy, robots_);
  fill(ux.data() + at, u.ux, robots_), fill(uy.data() + at, u.uy, robots_);
}

}  // namespace swarmbox
