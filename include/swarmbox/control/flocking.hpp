#pragma once
// Reynolds flocking of double integrators: alignment (R1), cohesion (R2), separation (R3) over the
// network, optional tracking of a moving reference, avoidance of the world's obstacles and a
// feedback towards a goal. On a complete network alignment and cohesion cost O(N) (the means:
// Σ_j (v_j − v_i) = N (v̄ − v_i)); on a radius network every term runs over the grid's neighbour
// lists, and obstacles within a finite range through an obstacle grid.
#include <optional>
#include <vector>

#include "swarmbox/control/flocking_lanes.hpp"
#include "swarmbox/control/olfati_saber.hpp"
#include "swarmbox/sim/network.hpp"
#include "swarmbox/sim/obstacle_grid.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// v_ref at time t: [−Rω sin ωt, Rω cos ωt].
Vec2 circle_reference_velocity(const CircleReference& reference, double t);

/// The damping c₂ a goal feedback uses: as given, or 2√c₁ (critical damping) when unset (< 0).
double goal_damping(const GoalFeedback& goal);

/// The state copied in the network's cell order, as each way of summing reads it.
struct FlockingScratch {
  SlotCopy slots;      // a walk over the grid
  ScratchVector<double> sum_x, sum_y;  // the walk's sums by slot
  LocalityCopy local;  // the rows by slot
};

/// The flocking law of one world, with what it precomputes once (the obstacle grid).
class FlockingLaw {
 public:
  /// Keeps references to both: they must outlive the law.
  FlockingLaw(const FlockingSpec& spec, const std::vector<Obstacle>& obstacles);
  /// Fills u(k) for every robot; `network` is up to date with the state.
  void compute(const State& state, const Network& network, Controls& u) const;

 private:
  void add_avoidance_and_goal(const State& state, Controls& u) const;
  const FlockingSpec& spec_;
  const std::vector<Obstacle>& obstacles_;
  std::optional<ObstacleGrid> near_;            // the obstacles within a finite range of each robot
  std::optional<OlfatiSaberConstants> olfati_;  // law: olfati_saber
  FlockingLanes lanes_;                         // the sums in vector lanes, where they cover the law
  mutable FlockingScratch scratch_;
};

/// −β ∇U_rep(d) summed over the obstacles that act on a robot at p.
Vec2 obstacle_repulsion(const ObstacleAvoidanceSpec& avoid, const std::vector<Obstacle>& obstacles,
                        const ObstacleGrid* near, Vec2 p);

/// Fills u(k) for every robot (a FlockingLaw made for this one call).
void flocking_controls(const FlockingSpec& spec, const std::vector<Obstacle>& obstacles, const State& state,
                       const Network& network, Controls& u);

}  // namespace swarmbox
