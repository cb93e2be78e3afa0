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
    for (std::size_t i = 0; i < robots_; ++i) {
      held_->has_heading[i] = has_heading(world.robots[i].model);
      held_->integrators_only = held_->integrators_only && !held_->has_heading[i];
    }
  }
  // the whole series up front: growing it step by step copied it over and over
  const auto recorded = static_cast<std::size_t>(world.time.steps / stride_) + 2;
  time.reserve(recorded);
  for (Series* series : {&x, &y, &heading, &speed, &vx, &vy})
    if (heading_series() || (series != &heading && series != &speed)) series->reserve(recorded * robots_);
}

Record::Record(std::size_t robots) : robots_(robots), stride_(1), last_step_(0) {}

void Record::observe(const State& s, const Controls&) {
  if (!samples_at(s.step)) return;
  if (held_) hold(s);
  time.push_back(s.time);
  append(x, s.x, robots_), append(y, s.y, robots_);
  if (heading_series()) append(heading, s.heading, robots_), append(speed, s.speed, robots_);
  append(vx, s.vx, robots_), append(vy, s.vy, robots_);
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
