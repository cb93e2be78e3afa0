#include "backend_box2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "swarmbox/sim/drive.hpp"
#include "swarmbox/sim/dynamics.hpp"

namespace swarmbox {
namespace {

// Fixture user data: index + 1, with a tag bit for obstacles and one for walls (0 means "not ours").
constexpr std::uintptr_t kObstacleTag = std::uintptr_t{1} << 62;
constexpr std::uintptr_t kWallTag = std::uintptr_t{1} << 61;
constexpr std::uintptr_t kStaticTags = kObstacleTag | kWallTag;

// Robots touch without friction or bounce: the contact only removes the approaching motion.
b2FixtureDef circle_fixture(const b2CircleShape& shape, std::uintptr_t tag) {
  b2FixtureDef def;
  def.shape = &shape;
  def.density = 1.0f;
  def.friction = 0.0f;
  def.restitution = 0.0f;
  def.userData.pointer = tag;
  return def;
}

}  // namespace

Box2DBackend::Box2DBackend(const World& world, const State& initial) : world_(world) {
  b2world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  b2world_->SetAllowSleeping(false);  // a sleeping body ignores the velocities we set
  b2world_->SetContactListener(&listener_);

  for (std::size_t j = 0; j < world.obstacles.size(); ++j) {
    const Obstacle& o = world.obstacles[j];
    b2BodyDef def;
    def.type = b2_staticBody;
    def.position.Set(static_cast<float>(o.center.x), static_cast<float>(o.center.y));
    b2Body* body = b2world_->CreateBody(&def);
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(o.radius);  // radius 0: a point obstacle
    const b2FixtureDef fixture = circle_fixture(shape, kObstacleTag | (j + 1));
    body->CreateFixture(&fixture);
  }

  // the arena's sides as edges of one static body: a robot meets them like a wall, not a box
  const std::vector<WallSegment> walls = wall_segments(world);
  if (!walls.empty()) {
    b2BodyDef def;
    def.type = b2_staticBody;
    b2Body* body = b2world_->CreateBody(&def);
    for (std::size_t w = 0; w < walls.size(); ++w) {
      b2EdgeShape edge;
      edge.SetTwoSided(b2Vec2(static_cast<float>(walls[w].from.x), static_cast<float>(walls[w].from.y)),
                       b2Vec2(static_cast<float>(walls[w].to.x), static_cast<float>(walls[w].to.y)));
      edge.m_radius = 0.0f;  // no skin: contact begins where geometry says it does, as for circles
      b2FixtureDef fixture;
      fixture.shape = &edge;
      fixture.friction = 0.0f;
      fixture.restitution = 0.0f;
      fixture.userData.pointer = kWallTag | (w + 1);
      body->CreateFixture(&fixture);
    }
  }

  bodies_.reserve(world.robots.size());
  for (std::size_t i = 0; i < world.robots.size(); ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.fixedRotation = true;  // the heading is the model's, not the body's
    def.allowSleep = false;
    const Vec2 at = footprint_of(world, initial, i);  // the collision circle, ahead of a GRITSbot's axle
    def.position.Set(static_cast<float>(at.x), static_cast<float>(at.y));
    b2Body* body = b2world_->CreateBody(&def);
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(world.robots[i].radius);
    const b2FixtureDef fixture = circle_fixture(shape, i + 1);
    body->CreateFixture(&fixture);
    bodies_.push_back(body);
  }
  tunnel_from_ = std::numeric_limits<double>::infinity();
  for (const Robot& r : world.robots) tunnel_from_ = std::min(tunnel_from_, 0.5 * r.radius);
}

void Box2DBackend::ContactQueue::BeginContact(b2Contact* contact) {
  const std::uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
  const std::uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
  if (a == 0 || b == 0) return;
  const auto index = [](std::uintptr_t tag) { return static_cast<std::uint32_t>((tag & ~kStaticTags) - 1); };
  if ((a & kStaticTags) && (b & kStaticTags)) return;  // static bodies never touch
  if (a & kWallTag) {
    begins.push_back({PairKind::robot_wall, index(b), index(a)});
  } else if (b & kWallTag) {
    begins.push_back({PairKind::robot_wall, index(a), index(b)});
  } else if (a & kObstacleTag) {
    begins.push_back({PairKind::robot_obstacle, index(b), index(a)});
  } else if (b & kObstacleTag) {
    begins.push_back({PairKind::robot_obstacle, index(a), index(b)});
  } else {
    begins.push_back({PairKind::robot_robot, std::min(index(a), index(b)), std::max(index(a), index(b))});
  }
}

void Box2DBackend::warn_near_translation_cap(std::int64_t step, std::size_t robot, double per_step) {
  warned_cap_ = true;
  std::ostringstream msg;
  msg << "step " << step << ": robot " << robot << " moves " << per_step << " m per step, over half of Box2D's cap of "
      << b2_maxTranslation
      << " m per step; above the cap Box2D silently slows bodies and the run leaves the model "
         "(use a smaller dt or physics: euler)";
  warnings_.push_back(msg.str());
}

void Box2DBackend::step(const Controls& u, State& state) {
  const double dt = world_.time.dt;
  // drive: each body moves with its model's velocity at step k
  double longest = 0.0;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const double per_step = std::abs(state.speed[i]) * dt;
    longest = std::max(longest, per_step);
    if (!warned_cap_ && per_step > 0.5 * b2_maxTranslation) warn_near_translation_cap(state.step, i, per_step);
    Vec2 v{state.vx[i], state.vy[i]};
    if (const double d = drive_of(world_, i).footprint_offset; d > 0.0) {
      // a circle ahead of the axle goes where the axle's step and the turn put it
      const Model model = world_.robots[i].model;
      const double theta = state.heading[i] + dt * drive_velocity(drive_of(world_, i), model, u[i]).omega;
      const b2Vec2 now = bodies_[i]->GetPosition();
      v = {(state.x[i] + dt * state.vx[i] + d * std::cos(theta) - now.x) / dt,
           (state.y[i] + dt * state.vy[i] + d * std::sin(theta) - now.y) / dt};
    }
    bodies_[i]->SetLinearVelocity(b2Vec2(static_cast<float>(v.x), static_cast<float>(v.y)));
  }
  b2world_->SetContinuousPhysics(!(longest < tunnel_from_));

  b2world_->Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);

  // sense: positions come back from Box2D; the models' other states advance in double
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const b2Body& body = *bodies_[i];
    const b2Vec2 p = body.GetPosition();
    state.x[i] = p.x;
    state.y[i] = p.y;
    const Model model = world_.robots[i].model;
    // Without contact the velocity comes back exactly as set (no damping, no forces); a change
    // means the contact solver acted, and a double integrator carries that momentum on.
    const b2Vec2 v = body.GetLinearVelocity();
    if (model == Model::double_integrator &&
        (v.x != static_cast<float>(state.vx[i]) || v.y != static_cast<float>(state.vy[i])))
      set_velocity(i, {v.x, v.y}, state, pending_);
    advance_internal(model, dt, i, u, state, drive_of(world_, i), pending_);
    if (const double d = drive_of(world_, i).footprint_offset; d > 0.0) {
      state.x[i] = p.x - d * std::cos(state.heading[i]);
      state.y[i] = p.y - d * std::sin(state.heading[i]);
    }
  }
}

void Box2DBackend::finish() {
  // Box2D evaluates contacts at the start of a step; a zero-length step evaluates the final state
  // without moving anything, so contact events line up with the states geometry checks.
  b2world_->Step(0.0f, kVelocityIterations, kPositionIterations);
}

}  // namespace swarmbox
