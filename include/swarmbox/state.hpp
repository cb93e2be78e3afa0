#pragma once
// State: everything that changes during a run, stored per robot as arrays (structure of arrays),
// so that the per-step loops stream through memory. The six arrays live in one block, x then y
// then vx, vy, speed, heading, so that positions and velocities are each an N×2 column-major
// matrix that Python and Eigen can view without a copy.
#include <cstdint>
#include <span>
#include <vector>

#include "swarmbox/vec2.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// One per-robot array of a State: indexed like a vector, of a size fixed by the state.
class Column {
 public:
  double& operator[](std::size_t i) { return data_[i]; }
  double operator[](std::size_t i) const { return data_[i]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  double* data() { return data_; }
  const double* data() const { return data_; }
  double* begin() { return data_; }
  double* end() { return data_ + size_; }
  const double* begin() const { return data_; }
  const double* end() const { return data_ + size_; }

 private:
  friend struct State;
  double* data_ = nullptr;
  std::size_t size_ = 0;
};

struct State {
  State() = default;
  /// N robots, every field zero.
  explicit State(std::size_t robots);
  State(const State& other);
  State& operator=(const State& other);
  State(State&& other) noexcept;
  State& operator=(State&& other) noexcept;

  std::int64_t step = 0;
  double time = 0.0;  ///< step · dt [s]
  Column x, y;        ///< position [m]
  Column vx, vy;      ///< velocity [m/s]; for single integrators the velocity applied at this step
  Column speed;       ///< ‖v‖ (unicycle: its v state, may be negative) [m/s]
  Column heading;     ///< unicycle θ; integrators: direction of velocity (kept when at rest) [rad]

  std::size_t size() const { return x.size(); }
  Vec2 position(std::size_t i) const { return {x[i], y[i]}; }
  Vec2 velocity(std::size_t i) const { return {vx[i], vy[i]}; }

 private:
  void bind();
  std::vector<double> storage_;  // x | y | vx | vy | speed | heading, N each
};

/// Control inputs at one step: (ux, uy) for integrators (a velocity or an acceleration), (u₁, u₂)
/// for unicycles (acceleration along the heading, turn rate).
struct Controls {
  Controls() = default;
  /// N robots, every input zero.
  explicit Controls(std::size_t robots) : ux(robots, 0.0), uy(robots, 0.0) {}
  Controls(std::vector<double> ux_, std::vector<double> uy_) : ux(std::move(ux_)), uy(std::move(uy_)) {}

  std::vector<double> ux, uy;
  std::size_t size() const { return ux.size(); }
  Vec2 operator[](std::size_t i) const { return {ux[i], uy[i]}; }
  void set(std::size_t i, Vec2 u) {
    ux[i] = u.x;
    uy[i] = u.y;
  }
};

/// The state at step 0, from each robot's initial conditions.
State initial_state(const World& world);

}  // namespace swarmbox
