#pragma once
// Robot–robot contacts as a walk over a radius network's grid finds them (NeighborSearch::walk),
// for the collision monitor to take instead of a search of its own at that step: the walk has
// every pair within ρ in hand already (issue 25: one pass where one pass will do).
#include <cstdint>
#include <limits>
#include <vector>

namespace swarmbox {

/// The closest pair a search has met: least clearance, then least squared distance, then least
/// (a, b). Every search of the closest pair keeps this order, so which of several equally close
/// pairs is named does not depend on the order the pairs were met in.
struct ClosestPair {
  double clearance = std::numeric_limits<double>::infinity();
  double d2 = std::numeric_limits<double>::infinity();
  std::uint32_t a = 0, b = 0;  // robot ids, a < b

  bool closer(double c, double dd, std::uint32_t i, std::uint32_t j) const {
    if (c != clearance) return c < clearance;
    if (dd != d2) return dd < d2;
    return i != a ? i < a : j < b;
  }
  void meet(double c, double dd, std::uint32_t i, std::uint32_t j) {
    if (closer(c, dd, i, j)) clearance = c, d2 = dd, a = i, b = j;
  }
  void meet(const ClosestPair& o) { meet(o.clearance, o.d2, o.a, o.b); }
};

struct WalkedContacts {
  struct Contact {
    std::uint32_t a, b;  // robot ids, a < b
    double clearance;    // < 0
  };
  /// Every pair closer than the sum of its radii (clearance < 0), in no particular order.
  std::vector<Contact> contacts;
  /// The closest pair within ρ.
  ClosestPair closest;
  /// That pair is the closest of all: every contact lies within ρ (2·r_max ≤ ρ) and no pair
  /// beyond ρ can come closer (its clearance ≤ ρ − 2·r_max).
  bool exact = false;
};

}  // namespace swarmbox
