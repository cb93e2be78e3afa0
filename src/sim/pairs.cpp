#include "swarmbox/sim/pairs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarmbox {

void PairSearch::find(std::span<const double> x, std::span<const double> y, double rho, NeighborPairs& out,
                      bool distances) {
  if (!(rho > 0.0)) throw std::invalid_argument("pair radius must be > 0");
  grid_.build(x, y, rho);
  parts_.resize(x.size() >= kParallelFrom ? worker_threads() : 1);
  grid_.close_slot_pairs(rho, parts_);
  const auto px = grid_.sorted_x(), py = grid_.sorted_y();
  // the parts joined in part order (the order of a serial pass), slots turned into robot ids
  std::vector<std::size_t> offset(parts_.size() + 1, 0);
  for (std::size_t p = 0; p < parts_.size(); ++p) offset[p + 1] = offset[p] + parts_[p].value.size();
  const std::size_t count = offset.back();
  out.i.resize(count);
  out.j.resize(count);
  out.distance.resize(distances ? count : 0);
  const auto id = grid_.order();
  run_chunks(parts_.size(), [&](std::size_t p) {
    std::size_t k = offset[p];
    for (auto [a, b] : parts_[p].value) {
      const std::uint32_t u = id[a], v = id[b];
      out.i[k] = std::min(u, v);
      out.j[k] = std::max(u, v);
      if (distances) out.distance[k] = std::sqrt((px[b] - px[a]) * (px[b] - px[a]) + (py[b] - py[a]) * (py[b] - py[a]));
      ++k;
    }
  });
}

}  // namespace swarmbox
