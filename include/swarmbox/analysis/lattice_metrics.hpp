#pragma once
// Olfati-Saber's measures of how close a flock is to an α-lattice, over its α-net (every pair closer
// than the range r): the deviation energy, the relative connectivity and the velocity mismatch.
#include <cmath>
#include <cstdint>
#include <vector>

#include "swarmbox/sim/network.hpp"
#include "swarmbox/state.hpp"

namespace swarmbox {

struct LatticeMeasures {
  std::size_t edges = 0;                ///< |E|: pairs closer than r
  double deviation_energy = 0.0;        ///< E(q) = Σ_edges (‖q_j − q_i‖ − d)² / (|E| + 1) [m²]
  double relative_connectivity = 0.0;   ///< rank(L)/(N − 1) = (N − components)/(N − 1); 1: connected
  double velocity_mismatch = 0.0;       ///< (1/N) Σ_i ‖p_i − p̄‖² [m²/s²]
  double mean_neighbor_distance = NAN;  ///< mean edge length [m]
};

/// The measures at a state, from rows of the pairs closer than r (each pair in both rows).
LatticeMeasures measure_lattice(const State& state, const Neighbors& within_range, double d,
                                std::vector<std::uint32_t>& scratch);

/// Connected components of symmetric rows (each edge listed both ways), by union–find.
int connected_components(const Neighbors& rows, std::size_t n, std::vector<std::uint32_t>& parent);
/// The components themselves, from rows by robot id (Network::neighbors()): each sorted, ordered by
/// their first robot.
std::vector<std::vector<int>> component_groups(const Neighbors& rows, std::size_t n, std::vector<std::uint32_t>& parent);

/// The measures over a run: at the start, at the end, and decimated in time (lattice.png).
struct LatticeOutcome {
  double d = 0.0, r = 0.0;  ///< the lattice distance and range [m]
  LatticeMeasures initial, final;
  double min_connectivity = 1.0;
  std::vector<double> times, deviation_energy, connectivity, velocity_mismatch, obstacle_contacts;
};

}  // namespace swarmbox
