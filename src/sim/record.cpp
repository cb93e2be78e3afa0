#include "swarmbox/sim/record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <utility>

#include "swarmbox/sim/parallel.hpp"

namespace swarmbox {
namespace {

// one sample of the quantities for every robot, appended as floats: the series grow unfilled (each
// value written once; filled with zeros first, it was written twice) and are backed ahead of the
// writes (populate_ahead), so the workers write their robots' stretches without faulting the same
// pages in turn
void append(std::initializer_list<std::pair<Record::Series*, const double*>> columns,
            std::size_t robots) {
  const std::size_t at = columns.begin()->first->size();
  for (const auto& [series, values] : columns) series->resize(at + robots);
  parallel_for(robots, [&](std::size_t first, std::size_t last) {
    for (const auto& [series, values] : columns) {
      float* out = series->data() + at;
      for (std::size_t i = first; i < last; ++i) out[i] = static_cast<float>(values[i]);
    }
  }, kParallelLightFrom);
}

// moving as a series says it: the float sample of the speed against the rest speed
bool moving(double speed) {
  return std::fabs(static_cast<float>(speed)) >= Record::kRestSpeed;
}

}  // namespace

Record::Record(const World& world, std::size_t max_samples, std::size_t budget)
    : robots_(world.robots.size()), last_step_(world.time.steps) {
  const std::size_t samples = std::clamp<std::size_t>(budget / std::max<std::size_t>(1, robots_), 2, max_samples);
  stride_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(static_cast<double>(world.time.steps) /
                                                                          static_cast<double>(samples - 1))));
  if (!std::all_of(world.robots.begin(), world.robots.end(), [](const Robot& b) { return has_heading(b.model); })) {
    held_.emplace();
    held_->start.resize(robots_), held_->end.resize(robots_);
    held_->vx.resize(robots_), held_->vy.resize(robots_);
    held_->by_velocity.resize(robots_), held_->has_heading.resize(robots_);
    held_->integrators_only = true;
    for (std::size_t i = 0; i < robots_; ++i) {
      held_->has_heading[i] = has_heading(world.robots[i].model);
      held_->integrators_only = held_->integrators_only && !held_->has_heading[i];
    }
  }
  // the whole series up front: growing it step by step copied it over and over
  const auto recorded = static_cast<std::size_t>(world.time.steps / stride_) + 2;
  time.reserve(recorded);
  reserved_ = recorded * robots_;
  for (Series* series : {&x, &y, &heading, &speed, &vx, &vy})
    if (heading_series() || (series != &heading && series != &speed)) series->reserve(reserved_);
}

Record::Record(std::size_t robots) : robots_(robots), stride_(1), last_step_(0) {}

void Record::observe(const State& s, const Controls&) {
  if (!samples_at(s.step)) return;
  if (held_) hold(s);
  populate_ahead((time.size() + 1) * robots_);
  time.push_back(s.time);
  if (heading_series())
    append({{&x, s.x.data()}, {&y, s.y.data()}, {&heading, s.heading.data()}, {&speed, s.speed.data()},
            {&vx, s.vx.data()}, {&vy, s.vy.data()}},
           robots_);
  else
    append({{&x, s.x.data()}, {&y, s.y.data()}, {&vx, s.vx.data()}, {&vy, s.vy.data()}}, robots_);
}

void Record::hold(const State& s) {
  Held& h = *held_;
  if (time.empty()) {  // the first sample: its heading is settled (Record reads it)
    for (std::size_t i = 0; i < robots_; ++i) h.start[i] = h.end[i] = static_cast<float>(s.heading[i]);
    return;
  }
  // later ones, as a series' hold reads them: the heading of the last sample that moved — an
  // integrator's is atan2 of that sample's velocity (its last non-zero one), worked out at the end
  if (h.integrators_only) {
    for (std::size_t i = 0; i < robots_; ++i) {  // without branches: the compiler vectorises it
      const bool m = moving(s.speed[i]);
      h.vx[i] = m ? s.vx[i] : h.vx[i];
      h.vy[i] = m ? s.vy[i] : h.vy[i];
      h.by_velocity[i] |= static_cast<std::uint8_t>(m);
    }
    return;
  }
  for (std::size_t i = 0; i < robots_; ++i) {
    if (!moving(s.speed[i])) continue;
    if (h.has_heading[i]) {
      h.end[i] = static_cast<float>(s.heading[i]);
    } else {
      h.vx[i] = s.vx[i], h.vy[i] = s.vy[i];
      h.by_velocity[i] = 1;
    }
  }
}

void Record::populate_ahead(std::size_t floats) {
  // the series' memory is backed a huge page at a time as the samples reach it, each in one call:
  // its first writes faulted it in at several times the cost (a flock's record cost as much as
  // its law at 10,000 robots)
  constexpr std::size_t kBlock = (std::size_t{2} << 20) / sizeof(float);
  if (floats <= populated_ || reserved_ < kBlock) return;
  const std::size_t upto = std::min(reserved_, (floats + kBlock - 1) / kBlock * kBlock);
  for (Series* series : {&x, &y, &heading, &speed, &vx, &vy})
    if (series->capacity() >= upto) populate_pages(series->data() + populated_, (upto - populated_) * sizeof(float));
  populated_ = upto;
}

double Record::start_heading(std::size_t robot) const {
  return held_ ? held_->start.at(robot) : heading.at(at(0, robot));
}

double Record::end_heading(std::size_t robot) const {
  if (held_) {
    const Held& h = *held_;
    return h.by_velocity.at(robot) ? static_cast<float>(std::atan2(h.vy[robot], h.vx[robot])) : h.end[robot];
  }
  float held = heading.at(at(0, robot));
  for (std::size_t k = 1; k < samples(); ++k)
    if (std::fabs(speed[at(k, robot)]) >= kRestSpeed) held = heading[at(k, robot)];
  return held;
}

}  // namespace swarmbox
