#pragma once
// Who hears whom, at each step: fixed graphs keep their neighbour lists, radius networks rebuild
// theirs from the spatial grid (O(N) for bounded density), complete networks list nobody — the
// controllers use the mean instead of N² terms.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <type_traits>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "swarmbox/sim/huge_pages.hpp"
#include "swarmbox/sim/parallel.hpp"
#include "swarmbox/sim/spatial_grid.hpp"
#include "swarmbox/sim/stencil_row.hpp"
#include "swarmbox/sim/walked_contacts.hpp"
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

  /// The two halves of find_by_slot: binning the points (the grid only) ...
  void bin(std::span<const double> x, std::span<const double> y, double rho);
  /// ... and laying out the rows by slot of the points last binned.
  void lay_out_rows(double rho, Neighbors& out);

  /// What a walk asks at each robot: the law's sum over its candidates, which writes to forward[0 ..
  /// k) those within ρ at slots above its own and returns k (room for every candidate and StencilRow::kSpare more; the walk
  /// joins them into components).
  using RowCallback = std::uint32_t (*)(void* context, const StencilRow& row, std::uint32_t* forward);
  /// Whether walk can run on the points last binned: their grid is a dense array.
  bool walkable() const { return grid_.dense(); }
  /// Calls row(context, candidates, forward) for every slot, from parallel workers, straight off
  /// the grid (no pairs, no rows laid out), and returns the connected components of the edges the
  /// rows reported.
  int walk(void* context, RowCallback row);
  std::span<const std::uint32_t> order() const { return grid_.order(); }
  std::span<const double> sorted_x() const { return grid_.sorted_x(); }
  std::span<const double> sorted_y() const { return grid_.sorted_y(); }
  /// From now on each walk also finds the robot–robot contacts among the edges the rows report
  /// (walked_contacts()), for robots of these radii (by id); `rho` is the search's.
  void check_contacts(std::vector<double> radius, double rho);
  bool checks_contacts() const { return !radius_.empty(); }
  /// What the last walk found (check_contacts).
  const WalkedContacts& walked_contacts() const { return contacts_; }

 private:
  // one worker's part of a walk: a row's edges, the edges leaving the part's slots, its joins
  struct WalkPart {
    std::vector<std::uint32_t> forward;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> between;
    int joined = 0;
    std::vector<WalkedContacts::Contact> contacts;
    ClosestPair closest;
  };
  // whether check_edges passes over every edge at least sqrt(nearest_d2) long
  bool farther_than_closest(const WalkPart& w, double nearest_d2) const;
  // the contacts and the closest pair among slot a's edges to forward[0 .. found)
  void check_edges(WalkPart& w, std::uint32_t a, const std::uint32_t* forward, std::uint32_t found) const;
  std::vector<double> radius_;  // check_contacts: by robot id
  double uniform_radius_ = -1.0, touching2_ = 0.0, max_radius_ = 0.0, rho_ = 0.0;
  WalkedContacts contacts_;
  SpatialGrid grid_;
  std::vector<PerWorker<WalkPart>> walk_;
  ScratchVector<std::uint32_t> parent_;
  std::vector<PerWorker<std::vector<std::pair<std::uint32_t, std::uint32_t>>>> pairs_;  // per part of the grid
  std::vector<std::uint32_t> fill_;
};

/// The robots' positions and velocities copied in a network's cell order (its locality_order), so
/// that a row's neighbours are read from nearby memory rather than from four arrays in random
/// places: what keeps the cost per robot flat from 1,000 to 100,000 robots on random starts.
/// The state copied in the walk's slot order, one array per coordinate (SlotState).
class SlotCopy {
 public:
  /// Copies s in the given order of robots (slot k is robot order[k]); only the velocities when
  /// the positions are at hand in that order already (`positions` false: Network::walk_x/walk_y).
  void gather(const State& s, std::span<const std::uint32_t> order, bool positions = true);
  /// The copy; its positions those given (each followed by SlotState::kSlotPadding readable
  /// entries), when gather() copied none.
  SlotState state(double rho, const double* x = nullptr, const double* y = nullptr) const;

 private:
  ScratchVector<double> values_;  // vx, vy, then x, y where copied: each n entries and the padding
  std::size_t stride_ = 0;
  bool copied_positions_ = true;
};

class LocalityCopy {
 public:
  struct Robot {
    double x, y, vx, vy;
  };
  /// Copies s in rows.locality_order (which must list every robot).
  void gather(const State& s, const Neighbors& rows) { gather(s, rows.locality_order); }
  /// Copies s in the given order of robots (slot k is robot order[k]).
  void gather(const State& s, std::span<const std::uint32_t> order);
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
  /// otherwise the same as neighbors(). Laid out on first asking in a step; safe from several threads.
  const Neighbors& rows() const;
  const NetworkSpec& spec() const { return spec_; }

  /// For a radius network that loses nothing and whose robots lie in a compact box (a dense grid):
  /// calls row(candidates, forward) for every robot, from parallel workers, with the slots of the
  /// cell order (robot walk_order()[k] at slot k) that may lie within ρ of it — the law tells those
  /// within ρ apart, writes those at higher slots to forward[0 .. k) (room for every candidate and
  /// StencilRow::kSpare more) and returns k — and counts the connected
  /// components of those edges on the way (walked_components()). No rows are laid out. Returns
  /// false, calling nothing, otherwise: then read rows().
  template <class Row>
  bool walk_rows(Row&& row) const {
    if (!walkable()) return false;  // (checked again: the caller may gather for the walk first)
    using R = std::remove_reference_t<Row>;
    walk_impl(const_cast<void*>(static_cast<const void*>(&row)),
              [](void* c, const StencilRow& candidates, std::uint32_t* forward) -> std::uint32_t {
                return (*static_cast<R*>(c))(candidates, forward);
              });
    return true;
  }
  /// Whether walk_rows runs at this step.
  bool walkable() const;
  /// Whether the last update() binned this very state at its step: then walk_rows' candidates
  /// were binned from s's own positions (a row callback reading s may report nearest_d2).
  bool binned_from(const State& s) const { return binned_from_ == &s && binned_step_ == s.step; }
  /// The robots in slot order for walk_rows.
  std::span<const std::uint32_t> walk_order() const { return search_.order(); }
  /// The positions update() binned, in walk_order(), each array followed by
  /// SpatialGrid::kCoordinatePadding zeros: a law walking the state binned (binned_from) needs no
  /// copy of its own.
  std::span<const double> walk_x() const { return search_.sorted_x(); }
  std::span<const double> walk_y() const { return search_.sorted_y(); }
  /// The number of connected components, when a walk of this step has counted them.
  std::optional<int> walked_components() const {
    return components_walked_.load(std::memory_order_acquire) ? std::optional<int>(walked_components_) : std::nullopt;
  }
  /// Each walk from now on also finds the robot–robot contacts of the robots it walks (radii by
  /// id), which the collision monitor takes instead of searching itself (walked_contacts()).
  void check_contacts(std::vector<double> radius) { search_.check_contacts(std::move(radius), spec_.rho); }
  /// The contacts a walk of this step found, when check_contacts asked for them; nullptr otherwise.
  const WalkedContacts* walked_contacts() const {
    return walked_components() && search_.checks_contacts() ? &search_.walked_contacts() : nullptr;
  }

 private:
  void walk_impl(void* context, NeighborSearch::RowCallback row) const;
  void set_from_adjacency();
  void set_complete_rows();
  void lose_messages();  // neighbours_ = the links of full_ that survive this step
  NetworkSpec spec_;
  std::size_t robots_;
  // A lossless radius network's rows are laid out on demand: after update() only its grid exists
  // (kBinned); rows() lays out the rows by slot (kBySlot), neighbors() the rows by id (kById).
  enum Layout : int { kBinned, kBySlot, kById };
  void lay_out(Layout wanted) const;
  mutable Neighbors neighbors_;
  mutable std::mutex laying_out_;
  mutable std::atomic<int> layout_{kById};
  Neighbors full_;  // a lossy network's links before this step's losses
  std::mt19937_64 losses_;
  mutable NeighborSearch search_;  // its scratch serves the walks too
  mutable int walked_components_ = 0;
  mutable std::atomic<bool> components_walked_{false};
  const State* binned_from_ = nullptr;  // what update() last binned, and at which step
  std::int64_t binned_step_ = -1;
};

}  // namespace swarmbox
