// The shipped worlds: each opens with a comment saying what it shows, validates, and is exercised
// by the outcome tests (a new world file must be added to a test list).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "support.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

TEST_CASE("every world file starts with a comment and loads and is covered by a test") {
  std::vector<std::string> covered = kContactFreeNavigationWorlds;
  covered.push_back("collision_no_repulsion.yaml");
  covered.push_back("swarm_navigation.yaml");
  for (const char* w : {"consensus_four_graphs.yaml", "unicycle_obstacle_radius.yaml", "unicycle_heading_start.yaml"})
    covered.push_back(w);  // tests/test_compare.cpp
  for (const char* w : {"study_consensus_time_vs_n.yaml", "study_flocking_fragmentation.yaml"})
    covered.push_back(w);  // tests/test_study.cpp
  for (const char* w : {"graph_complete", "graph_cycle", "graph_path", "graph_star", "graph_two_pairs", "digraph_cycle",
                        "digraph_leader", "digraph_two_roots", "all_to_all_5", "all_to_all_50", "all_to_all_100",
                        "all_to_all_5_repulsion", "convergence_vs_n"})
    covered.push_back(std::string("consensus_") + w + ".yaml");  // tests/test_consensus.cpp
  for (const char* w : {"r1_5", "r1_10", "r1r2_5", "r1r2_10", "r1r2r3_5", "r1r2r3_10", "separation_gains", "radius",
                        "circle_complete", "circle_radius", "swarm_1000", "swarm_10000", "obstacles_reynolds",
                        "olfati_saber_free", "olfati_saber_goal", "olfati_saber_obstacles"})
    covered.push_back(std::string("flocking_") + w + ".yaml");  // tests/test_flocking*.cpp
  covered.push_back("walls_corridor.yaml");  // tests/test_imperfect_sensing.cpp
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SWARMBOX_SOURCE_DIR) + "/worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().filename().string();
    CAPTURE(name);
    ++seen;
    CHECK(read_text(entry.path()).rfind("# ", 0) == 0);
    CHECK_NOTHROW(lab_world(name));
    CHECK(std::find(covered.begin(), covered.end(), name) != covered.end());
  }
  CHECK(seen == static_cast<int>(covered.size()));
  // Robotarium's examples: each is run against the numpy reference (tests/python/test_robotarium_reference.py)
  const std::string reference = read_text(std::string(SWARMBOX_SOURCE_DIR) + "/tests/python/test_robotarium_reference.py");
  int ported = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SWARMBOX_SOURCE_DIR) + "/worlds/robotarium")) {
    const std::string name = entry.path().filename().string();
    CAPTURE(name);
    ++ported;
    CHECK(read_text(entry.path()).rfind("# ", 0) == 0);
    CHECK_NOTHROW(lab_world("robotarium/" + name));
    const std::string stem = entry.path().stem().string();
    const bool pose = stem.rfind("go_to_pose_", 0) == 0;  // one parametrized test, law by law
    const bool tested = pose ? has(reference, "\"" + stem.substr(11) + "\"") : has(reference, stem + ".yaml");
    CHECK(tested);
  }
  CHECK(ported >= 8);
}

TEST_CASE("the 1000-robot swarm world runs in box2d with bodies stopping each other") {
  const World world = lab_world("swarm_navigation.yaml", {parse_override("time.duration=2")});
  REQUIRE(world.robots.size() == 1000);
  const RunResult r = simulate(world);
  CHECK(r.final.size() == 1000);
  // random starts overlap; by the end Box2D has pushed every pair apart to within its slop
  CHECK(*r.collisions.min_clearance() < -0.1);
  CollisionMonitor last(world);
  last.observe(r.final);
  CHECK(last.report().closest_robot_robot.clearance > -0.02);
  REQUIRE(r.box2d.has_value());
  CHECK(r.box2d->begin_events > 0);
}
