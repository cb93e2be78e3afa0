#pragma once
// physics: box2d — every robot a dynamic circle body, every obstacle a static one, zero gravity.
// Each step sets a body's velocity to the model's velocity at step k and lets Box2D move it, so
// contact-free motion is the Euler step (in float); where bodies touch, Box2D's solver decides.
#include <box2d/box2d.h>

#include <memory>

#include "swarmbox/sim/backend.hpp"

namespace swarmbox {

class Box2DBackend final : public Backend {
 public:
  Box2DBackend(const World& world, const State& initial);
  void step(const Controls& u, State& state) override;
  void finish() override;
  const std::vector<BodyPair>& contact_begins() const override { return listener_.begins; }

  /// Box2D's iteration counts per step (its testbed's values).
  static constexpr int kVelocityIterations = 8;
  static constexpr int kPositionIterations = 3;

 private:
  // Box2D calls these inside Step(); they only queue what happened.
  struct ContactQueue : b2ContactListener {
    std::vector<BodyPair> begins;
    void BeginContact(b2Contact* contact) override;
  };
  void warn_near_translation_cap(std::int64_t step, std::size_t robot, double per_step);

  const World& world_;
  std::unique_ptr<b2World> b2world_;
  std::vector<b2Body*> bodies_;
  ContactQueue listener_;
  bool warned_cap_ = false;
  // Box2D's continuous collision (time of impact against static bodies) is needed only when a
  // robot can pass through something within one step; in a crowd pressed against obstacles it
  // cost 88% of the step (its TOI loop goes over every contact per event)
  double tunnel_from_ = 0.0;  // a step this long may tunnel: half the smallest robot radius
};

}  // namespace swarmbox
