#include "swarmbox/analysis/lattice_metrics.hpp"

#include <algorithm>

namespace swarmbox {
namespace {

std::uint32_t root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

int connected_components(const Neighbors& rows, std::size_t n, std::vector<std::uint32_t>& parent) {
  // rows in cell order where the network has them (a neighbour's entry is then near in memory);
  // the number of pieces is the same either way
  const bool by_slot = rows.locality_order.size() == n;
  const std::vector<std::uint32_t>& begin = by_slot ? rows.locality_begin : rows.begin;
  const std::vector<std::uint32_t>& index = by_slot ? rows.locality_index : rows.index;
  parent.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) parent[i] = i;
  int count = static_cast<int>(n);
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t e = begin[i]; e < begin[i + 1]; ++e) {
      const std::uint32_t j = index[e];
      if (j < i) continue;  // each edge once
      const std::uint32_t a = root(parent, i), b = root(parent, j);
      // the larger root under the smaller: with path halving, the trees stay a hop or two deep
      if (a != b) parent[std::max(a, b)] = std::min(a, b), --count;
    }
  return count;
}

LatticeMeasures measure_lattice(const State& s, const Neighbors& rows, double d, std::vector<std::uint32_t>& scratch) {
  LatticeMeasures m;
  const std::size_t n = s.size();
  double deviation = 0.0, length = 0.0;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t e = rows.begin[i]; e < rows.begin[i + 1]; ++e) {
      const std::uint32_t j = rows.index[e];
      if (j < i) continue;
      const double l = norm(s.position(j) - s.position(i));
      // (‖q_j − q_i‖ − d)² over each edge once
      deviation += (l - d) * (l - d);
      length += l;
      ++m.edges;
    }
  m.deviation_energy = deviation / static_cast<double>(m.edges + 1);
  if (m.edges > 0) m.mean_neighbor_distance = length / static_cast<double>(m.edges);
  const int pieces = connected_components(rows, n, scratch);
  m.relative_connectivity =
      n > 1 ? static_cast<double>(static_cast<int>(n) - pieces) / static_cast<double>(n - 1) : 1.0;
  // (1/N) Σ ‖p_i − p̄‖²
  Vec2 mean;
  for (std::size_t i = 0; i < n; ++i) mean += s.velocity(i);
  mean = (1.0 / static_cast<double>(n)) * mean;
  for (std::size_t i = 0; i < n; ++i) m.velocity_mismatch += squared_norm(s.velocity(i) - mean);
  m.velocity_mismatch /= static_cast<double>(n);
  return m;
}

}  // namespace swarmbox
