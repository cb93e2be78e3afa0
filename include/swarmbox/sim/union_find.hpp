#pragma once
// Union–find over 0 .. n−1 with path halving, the larger root joined under the smaller: what
// counts the connected components of a network, from its rows or from a walk over its pairs.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace swarmbox {

inline std::uint32_t union_find_root(std::span<std::uint32_t> parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// Joins the trees of i and j: 1 if they were apart, 0 if already one.
inline int union_find_join(std::span<std::uint32_t> parent, std::uint32_t i, std::uint32_t j) {
  const std::uint32_t a = union_find_root(parent, i), b = union_find_root(parent, j);
  if (a == b) return 0;
  parent[std::max(a, b)] = std::min(a, b);
  return 1;
}

}  // namespace swarmbox
