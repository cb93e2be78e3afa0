#include "swarmbox/state.hpp"

#include <cmath>
#include <utility>

#include "swarmbox/sim/dynamics.hpp"

namespace swarmbox {

State::State(std::size_t robots) : storage_(6 * robots, 0.0) {
  bind();
}

State::State(const State& other) : step(other.step), time(other.time), storage_(other.storage_) {
  bind();
}

State& State::operator=(const State& other) {
  if (this == &other) return *this;
  step = other.step;
  time = other.time;
  storage_ = other.storage_;
  bind();
  return *this;
}

State::State(State&& other) noexcept : step(other.step), time(other.time), storage_(std::move(other.storage_)) {
  bind();
  other.storage_.clear();
  other.bind();
}

State& State::operator=(State&& other) noexcept {
  if (this == &other) return *this;
  step = other.step;
  time = other.time;
  storage_ = std::move(other.storage_);
  bind();
  other.storage_.clear();
  other.bind();
  return *this;
}

// Points the columns into the block: each holds N values, in the order the header documents.
void State::bind() {
  const std::size_t n = storage_.size() / 6;
  Column* columns[] = {&x, &y, &vx, &vy, &speed, &heading};
  for (std::size_t c = 0; c < 6; ++c) {
    columns[c]->data_ = n == 0 ? nullptr : storage_.data() + c * n;
    columns[c]->size_ = n;
  }
}

State initial_state(const World& world) {
  const std::size_t n = world.robots.size();
  State s(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Robot& r = world.robots[i];
    s.x[i] = r.init.position.x;
    s.y[i] = r.init.position.y;
    switch (r.model) {
      case Model::single_integrator:
        break;  // its velocity is the control, known once the controller has run
      case Model::unicycle:
        s.speed[i] = r.init.speed;
        s.heading[i] = r.init.heading;
        s.vx[i] = r.init.speed * std::cos(r.init.heading);
        s.vy[i] = r.init.speed * std::sin(r.init.heading);
        break;
      case Model::double_integrator:
        set_velocity(i, r.init.velocity, s);
        break;
      case Model::unicycle_kinematic:
      case Model::differential_drive:
        s.heading[i] = r.init.heading;  // its speed is the input's, known once the controller has run
        break;
    }
  }
  return s;
}

}  // namespace swarmbox
