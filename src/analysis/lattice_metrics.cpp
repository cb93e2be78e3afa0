#include "swarmbox/analysis/lattice_metrics.hpp"

#include <algorithm>

#include "swarmbox/sim/parallel.hpp"
#include "swarmbox/sim/union_find.hpp"

namespace swarmbox {

std::vector<std::vector<int>> component_groups(const Neighbors& rows, std::size_t n, std::vector<std::uint32_t>& parent) {
  parent.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) parent[i] = i;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t e = rows.begin[i]; e < rows.begin[i + 1]; ++e) union_find_join(parent, i, rows.index[e]);
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of(n, -1);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t root = union_find_root(parent, i);  // the smallest member: seen first
    if (group_of[root] < 0) group_of[root] = static_cast<int>(groups.size()), groups.emplace_back();
    groups[static_cast<std::size_t>(group_of[root])].push_back(static_cast<int>(i));
  }
  return groups;
}

int connected_components(const Neighbors& rows, std::size_t n, std::vector<std::uint32_t>& parent) {
  // rows in cell order where the network has them (a neighbour's entry is then near in memory);
  // the number of pieces is the same either way
  const bool by_slot = rows.locality_order.size() == n;
  const std::vector<std::uint32_t>& begin = by_slot ? rows.locality_begin : rows.begin;
  const std::vector<std::uint32_t>& index = by_slot ? rows.locality_index : rows.index;
  parent.resize(n);
  // each edge once (from its lower end), the larger root under the smaller: with path halving the
  // trees stay a hop or two deep
  auto join = [&](std::uint32_t i, std::uint32_t j) { return union_find_join(parent, i, j); };
  const std::size_t threads = worker_threads();
  if (!by_slot || n < kParallelFrom || threads == 1) {
    for (std::uint32_t i = 0; i < n; ++i) parent[i] = i;
    int count = static_cast<int>(n);
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t e = begin[i]; e < begin[i + 1]; ++e)
        if (index[e] > i) count -= join(i, index[e]);
    return count;
  }
  // Cell-ordered rows join mostly nearby slots: each worker joins the edges inside its own range
  // of slots (their trees stay inside it, so workers never touch the same entry), and the few edges
  // between ranges are joined afterwards. The count does not depend on the order of the joins.
  const std::size_t chunk = (n + threads - 1) / threads;
  std::vector<PerWorker<std::vector<std::pair<std::uint32_t, std::uint32_t>>>> between(threads);
  std::vector<PerWorker<int>> joined(threads, {0});
  run_chunks(threads, [&](std::size_t c) {
    const auto first = static_cast<std::uint32_t>(std::min(n, c * chunk));
    const auto last = static_cast<std::uint32_t>(std::min<std::size_t>(n, first + chunk));
    for (std::uint32_t i = first; i < last; ++i) parent[i] = i;
    int count = 0;
    for (std::uint32_t i = first; i < last; ++i)
      for (std::uint32_t e = begin[i]; e < begin[i + 1]; ++e) {
        const std::uint32_t j = index[e];
        if (j <= i) continue;
        if (j < last)
          count += join(i, j);
        else
          between[c].value.emplace_back(i, j);
      }
    joined[c].value = count;
  });
  int count = static_cast<int>(n);
  for (std::size_t c = 0; c < threads; ++c) {
    count -= joined[c].value;
    for (auto [i, j] : between[c].value) count -= join(i, j);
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
