#pragma once
// The floor every Box2D-backed simulator pays: the world's robots (and obstacles) as bare Box2D
// bodies moving at their initial velocities, stepped with no controller and no checks.
#include <box2d/box2d.h>

#include <memory>

#include "swarmbox/world.hpp"

namespace swarmbox::bench {

/// A Box2D world with the world's bodies, as the box2d backend makes them; robots move with
/// `velocity` if given, else their initial velocity.
inline std::unique_ptr<b2World> bare_box2d(const World& world, const b2Vec2* velocity = nullptr) {
  auto b2world = std::make_unique<b2World>(b2Vec2(0, 0));
  b2world->SetAllowSleeping(false);
  for (const Obstacle& o : world.obstacles) {
    b2BodyDef def;
    def.position.Set(static_cast<float>(o.center.x), static_cast<float>(o.center.y));
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(o.radius);
    b2world->CreateBody(&def)->CreateFixture(&shape, 1.0f);
  }
  for (const Robot& r : world.robots) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.fixedRotation = true;
    def.position.Set(static_cast<float>(r.init.position.x), static_cast<float>(r.init.position.y));
    def.linearVelocity =
        velocity ? *velocity : b2Vec2(static_cast<float>(r.init.velocity.x), static_cast<float>(r.init.velocity.y));
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(r.radius);
    b2world->CreateBody(&def)->CreateFixture(&shape, 1.0f);
  }
  return b2world;
}

}  // namespace swarmbox::bench
