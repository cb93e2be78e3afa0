#pragma once
// Collision validation from exact geometry, every step, in every backend: the surface-to-surface
// clearance of each robot to each obstacle and to every other robot. A collision is clearance < 0
// (the bodies overlap; exactly touching, clearance 0, is not, so point robots may meet without
// colliding); an episode is a run of consecutive steps in which a pair collides.
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "swarmbox/sim/obstacle_grid.hpp"
#include "swarmbox/sim/spatial_grid.hpp"
#include "swarmbox/sim/walked_contacts.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

enum class PairKind : std::uint8_t { robot_obstacle, robot_robot, robot_wall };

/// A robot and what it touched: obstacle index b, robot b (then a < b), or wall b (wall_segments()).
/// Robot indices take 30 bits of the key (the loader refuses more than 10^8 robots).
struct BodyPair {
  PairKind kind = PairKind::robot_obstacle;
  std::uint32_t a = 0, b = 0;
  std::uint64_t key() const;
  static BodyPair from_key(std::uint64_t key);
  friend bool operator==(const BodyPair&, const BodyPair&) = default;
};

struct PairContacts {
  BodyPair pair;
  std::int64_t episodes = 0;
  std::int64_t first_step = 0;
  std::int64_t steps_in_contact = 0;
  double min_clearance = 0.0;  ///< deepest overlap of this pair [m] (< 0)
};

/// The closest approach of one kind of pair over the run.
struct ClosestApproach {
  double clearance = std::numeric_limits<double>::infinity();  ///< [m]
  std::int64_t step = -1;
  BodyPair pair;
  bool measured() const { return step >= 0; }
};

struct CollisionReport {
  std::int64_t episodes = 0, robot_obstacle = 0, robot_robot = 0, robot_wall = 0;
  std::optional<std::int64_t> first_step;
  std::vector<PairContacts> pairs;  ///< in order of first contact
  ClosestApproach closest_robot_obstacle, closest_robot_robot, closest_robot_wall;
  /// min over every kind; nullopt when there is nothing to measure (one robot, no obstacles, no walls)
  std::optional<double> min_clearance() const;
};

class CollisionMonitor {
 public:
  explicit CollisionMonitor(const World& world);
  /// Checks every pair at the state's step. `walked`: the robot–robot contacts a walk over a radius
  /// network found at this very state (robots at their positions), taken instead of a search
  /// when it is exact.
  void observe(const State& state, const WalkedContacts* walked = nullptr);
  const CollisionReport& report() const { return report_; }
  /// The closest robot–robot clearance at the last observed step (+∞ with fewer than two robots).
  double step_robot_clearance() const { return step_closest_; }

 private:
  struct StepContact {
    std::uint64_t key;
    double clearance;
    bool operator<(const StepContact& o) const { return key < o.key; }
  };
  void check_robot_obstacle(const State& s);
  void check_robot_robot(const State& s);
  void take_robot_robot(const WalkedContacts& walked, std::int64_t step);
  bool points_still_coincide(const State& s);
  void check_robot_wall(const State& s);

  const World& world_;
  std::vector<double> radius_;  // each robot's, read in the innermost loop
  std::vector<WallSegment> walls_;
  State footprints_;  // the state at the robots' collision circles, when any is ahead of its axle
  double max_radius_ = 0.0;
  CollisionReport report_;
  std::unordered_map<std::uint64_t, std::size_t> pair_index_;  // key → report_.pairs
  std::vector<StepContact> step_contacts_;                     // found at this step
  struct Touching {
    std::uint64_t key;
    std::size_t index;  // in report_.pairs
  };
  std::vector<Touching> touching_, touching_before_;               // sorted by key, at this / the last step
  double step_closest_ = std::numeric_limits<double>::infinity();  // robot–robot, last step: the next guess
  std::vector<std::pair<double, double>> coincident_;              // point robots' positions, sorted
  SpatialGrid grid_;
  struct alignas(64) PartResult {  // what one part of the grid found, on its own worker (and cache line)
    std::vector<StepContact> contacts;
    ClosestPair best;
  };
  std::vector<PartResult> parts_;
  ObstacleGrid near_obstacles_;  // the obstacles within obstacle_reach_ of a point
  double obstacle_reach_ = 0.0;
};

/// For each robot, 1 when it overlaps an obstacle or another robot in this state (clearance < 0).
std::vector<std::uint8_t> robots_in_contact(const World& world, const State& state);

/// What Box2D's contact events said, next to what geometry said.
struct Box2DCrossCheck {
  std::int64_t begin_events = 0;
  std::vector<BodyPair> only_box2d, only_geometry;  ///< pairs one side saw touch and the other not
  bool agrees() const { return only_box2d.empty() && only_geometry.empty(); }
};

Box2DCrossCheck cross_check(const CollisionReport& geometry, const std::vector<BodyPair>& box2d_begins);

}  // namespace swarmbox
