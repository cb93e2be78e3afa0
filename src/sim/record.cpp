#include "swarmbox/sim/record.hpp"

#include <algorithm>
#include <cmath>

namespace swarmbox {

Record::Record(const World& world, std::size_t max_samples, std::size_t budget)
    : robots_(world.robots.size()), last_step_(world.time.steps) {
  const std::size_t samples = std::clamp<std::size_t>(budget / std::max<std::size_t>(1, robots_), 2, max_samples);
  stride_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(static_cast<double>(world.time.steps) /
                                                                          static_cast<double>(samples - 1))));
  // the whole series up front: growing it step by step copied it over and over
  const auto recorded = static_cast<std::size_t>(world.time.steps / stride_) + 2;
  time.reserve(recorded);
  for (std::vector<float>* series : {&x, &y, &heading, &speed, &vx, &vy, &ux, &uy}) series->reserve(recorded * robots_);
}

Record::Record(std::size_t robots) : robots_(robots), stride_(1), last_step_(0) {}

void Record::observe(const State& s, const Controls& u) {
  if (s.step % stride_ != 0 && s.step != last_step_) return;
  time.push_back(s.time);
  for (std::size_t i = 0; i < robots_; ++i) {
    x.push_back(static_cast<float>(s.x[i]));
    y.push_back(static_cast<float>(s.y[i]));
    heading.push_back(static_cast<float>(s.heading[i]));
    speed.push_back(static_cast<float>(s.speed[i]));
    vx.push_back(static_cast<float>(s.vx[i]));
    vy.push_back(static_cast<float>(s.vy[i]));
    ux.push_back(static_cast<float>(u.ux[i]));
    uy.push_back(static_cast<float>(u.uy[i]));
  }
}

}  // namespace swarmbox
