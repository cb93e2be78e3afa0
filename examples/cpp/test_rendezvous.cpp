// The team's CI test: the swarm meets, and no two bodies ever touch.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>  // sim.summary()

#include "rendezvous.hpp"

using namespace swarmbox;

namespace {

const bool registered = (register_rendezvous(), true);

double cohesion_radius(const State& s) {
  Vec2 c;
  for (std::size_t i = 0; i < s.size(); ++i) c += s.position(i);
  c = (1.0 / static_cast<double>(s.size())) * c;
  double r = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) r = std::max(r, norm(s.position(i) - c));
  return r;
}

}  // namespace

TEST_CASE("the swarm gathers without a single collision") {
  REQUIRE(registered);
  Simulation sim(load_world(RENDEZVOUS_WORLD));
  const double start = cohesion_radius(sim.state());
  while (!sim.done()) sim.step();
  CHECK_MESSAGE(sim.collisions().episodes == 0, sim.summary()["collisions"].dump(2));
  CHECK(cohesion_radius(sim.state()) < start / 3);  // they met
  CHECK(*sim.collisions().min_clearance() > 0.0);
}

TEST_CASE("without avoidance the same swarm collides, so the test above can fail") {
  Simulation sim(load_world(RENDEZVOUS_WORLD, {{"controller.avoid", "0"}}));
  while (!sim.done()) sim.step();
  CHECK(sim.collisions().episodes > 0);
}

TEST_CASE("a bad key in the world names its file, line and key") {
  try {
    load_world(RENDEZVOUS_WORLD, {{"controller.gian", "2"}});
    FAIL("loaded");
  } catch (const WorldError& e) {
    CHECK(e.key_path() == "controller.gian");
    CHECK(std::string(e.what()).find("did you mean 'gain'?") != std::string::npos);
  }
}
