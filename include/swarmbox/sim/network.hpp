#pragma once
// Who hears whom, at each step: fixed graphs keep their neighbour lists, radius networks rebuild
// theirs from the spatial grid (O(N) for bounded density), complete networks list nobody — the
// controllers use the mean instead of N² terms.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "swarmbox/sim/parallel.hpp"
#include "swarmbox/sim/spatial_grid.hpp"
#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// Neighbour lists in compressed rows: robot i hears index[begin[i] .. begin[i+1]), with weights.
struct Neighbors {
  std::vector<std::uint32_t> begin, index;
  std::vector<double> weight;
  /// For radius networks (weights all 1), the same rows in the grid's cell order: slot k is robot
  /// locality_order[k], its neighbours the slots locality_index[locality_begin[k] ..
  /// locality_begin[k+1]), in the order of its row by id. Visited by slot, a row's neighbours sit
  /// in nearby memory (the id order of random starts is random in space). Empty otherwise.
  std::vector<std::uint32_t> locality_order, locality_begin, locality_index;
  std::size_t size() const { return begin.empty() ? 0 : begin.size() - 1; }
};

/// Finds every pair closer than ρ through the grid (O(N) for bounded density) and lays them out as
/// rows; keeps its scratch between calls, so a search per step allocates nothing once warm.
class NeighborSearch {
 public:
  /// Rows of every robot within ρ (strictly) of each robot, weights 1. `sorted`: each row in
  /// ascending index order (otherwise the grid's order, which is deterministic but arbitrary).
  void find(std::span<const double> x, std::span<const double> y, double rho, Neighbors& out, bool sorted);
  /// The same rows by slot of the cell order only (locality_*); begin, index and weight are left
  /// empty until rows_by_id fills them.
  void find_by_slot(std::span<const double> x, std::span<const double> y, double rho, Neighbors& out);

 private:
  SpatialGrid grid_;
  std::vector<PerWorker<std::vector<std::pair<std::uint32_t, std::uint32_t>>>> pairs_;  // per part of the grid
  std::vector<std::uint32_t> fill_;
};

/// The robots' positions and velocities copied in a network's cell order (its locality_order), so
/// that a row's neighbours are read from nearby memory rather than from four arrays in random
/// places: what keeps the cost per robot flat from 1,000 to 100,000 robots on random starts.
class LocalityCopy {
 public:
  struct Robot {
    double x, y, vx, vy;
  };
  /// Copies s in rows.locality_order (which must list every robot).
  void gather(const State& s, const Neighbors& rows);
  const Robot& at(std::uint32_t slot) const { return packed_[slot]; }

 private:
  std::vector<Robot> packed_;
};

/// Fills the rows by robot id (begin, index, weight) from the rows by slot (find_by_slot).
void rows_by_id(Neighbors& rows);

/// Puts each row in ascending index order (rows are short: insertion sort).
void sort_rows(Neighbors& rows);

/// Each robot's neighbours within ρ (pairs strictly closer than ρ), as sorted rows: what user
/// controllers query, e.g. for flocking on a radius network.
Neighbors neighbors(const State& state, double rho);

/// Every pair i < j with ‖p_i − p_j‖ < rho, found through the grid; sorted.
std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_within(std::span<const double> x, std::span<const double> y,
                                                                  double rho);

class Network {
 public:
  /// `seed` draws the lost messages of a lossy network (`dropout`).
  explicit Network(const NetworkSpec& spec, std::size_t robots, std::uint64_t seed = 0);
  /// Brings the lists up to date with the state (radius networks change; a lossy network loses
  /// each message afresh at each call, one call per step).
  void update(const State& state);
  /// Everyone hears everyone at this step (a complete network that loses nothing).
  bool complete() const { return spec_.type == NetworkSpec::Type::complete && spec_.dropout == 0.0; }
  /// Every row, by robot id (and, for a radius network that loses nothing, by slot of the cell
  /// order too). Safe to call from several threads.
  const Neighbors& neighbors() const;
  /// The rows as the step's own passes read them: for a radius network that loses nothing, by slot
  /// only (locality_*; begin and index filled only once neighbors() has been asked this step);
  /// otherwise the same as neighbors().
  const Neighbors& rows() const { return neighbors_; }
  const NetworkSpec& spec() const { return spec_; }

 private:
  void set_from_adjacency();
  void set_complete_rows();
  void lose_messages();  // neighbours_ = the links of full_ that survive this step
  NetworkSpec spec_;
  std::size_t robots_;
  mutable Neighbors neighbors_;  // its rows by id filled on demand (neighbors())
  mutable std::mutex by_id_;
  mutable std::atomic<bool> by_id_ready_{true};
  Neighbors full_;  // a lossy network's links before this step's losses
  std::mt19937_64 losses_;
  NeighborSearch search_;
};

}  // namespace swarmbox
