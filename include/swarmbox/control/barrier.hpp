#pragma once
// Barrier certificates in the decentralized form: each robot i solves its own
//   min ‖u_i − û_i‖²  s.t.  −2 (q_i − q_j)ᵀ u_i ≤ (γ/2) h_ij³,  h_ij = ‖q_i − q_j‖² − r_ij²
// for every neighbour j, plus the arena's boundary and the speed octagon (docs/worlds.md, "Safety").
// Both robots of a pair take half of the centralized constraint −2 (q_i − q_j)ᵀ (u_i − u_j) ≤ γ h³,
// so the pair keeps it whenever both solve theirs. Each QP has two unknowns: it is solved exactly
// by the incremental method below (no iterative solver, no tolerance to tune), robot by robot in
// parallel, and the result is the same whatever the number of threads.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "swarmbox/sim/network.hpp"
#include "swarmbox/vec2.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// The half-plane aᵀu ≤ b.
struct HalfPlane {
  Vec2 a;
  double b = 0.0;
};

/// The point of the half-planes' intersection closest to `target`, exactly: the optimum over the
/// first k planes moves only when plane k cuts it off, and then lies on plane k's line, where the
/// earlier planes leave an interval (Seidel's incremental method, O(m²) at worst for m planes).
/// nullopt when the intersection is empty.
std::optional<Vec2> closest_in_half_planes(Vec2 target, std::span<const HalfPlane> planes);

/// What one step of the filter did to one robot.
struct BarrierOutcome {
  double change = 0.0;    ///< ‖u − û‖ [m/s]
  bool infeasible = false;  ///< its QP had no solution: solved with every bound relaxed to ≥ 0 instead
};

/// The filter over a swarm of points q (the robots, or their projected points) with offsets l
/// (0 for single integrators, the projection distance for unicycles): the pair radius is
/// r + l_i + l_j and the boundary keeps r/2 + l_i from the walls, as Robotarium's unicycle
/// certificate does with r + 2l, so that the robots' own centres stay r apart.
class BarrierCertificate {
 public:
  BarrierCertificate(const BarrierSpec& spec, const std::optional<ArenaSpec>& arena, std::vector<double> offsets);

  /// Replaces u (the nominal velocities of the points) by the filtered ones; `outcomes` gets one
  /// entry per robot.
  void filter(std::span<const double> qx, std::span<const double> qy, std::vector<Vec2>& u,
              std::vector<BarrierOutcome>& outcomes);

  /// Pairs farther apart than this get no constraint: the sensing radius, or the distance beyond
  /// which no velocity inside the octagon can violate the constraint (∞ without either).
  double cutoff() const { return cutoff_; }

 private:
  void robot_planes(std::size_t i, std::span<const double> qx, std::span<const double> qy,
                    std::vector<HalfPlane>& planes) const;

  BarrierSpec spec_;
  std::optional<ArenaSpec> arena_;
  std::vector<double> offsets_;
  double max_offset_ = 0.0;
  double cutoff_ = 0.0;
  NeighborSearch search_;
  Neighbors near_;
  bool all_pairs_ = false;
};

}  // namespace swarmbox
