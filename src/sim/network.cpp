#include "swarmbox/sim/network.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarmbox {

std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_within(std::span<const double> x, std::span<const double> y,
                                                                  double rho) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  SpatialGrid grid;
  grid.build(x, y, rho);
  const double rho2 = rho * rho;
  grid.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    if (dx * dx + dy * dy < rho2) pairs.emplace_back(std::min(i, j), std::max(i, j));
  });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

Eigen::MatrixXd adjacency_matrix(const NetworkSpec& spec, const State& s) {
  const auto n = static_cast<Eigen::Index>(s.size());
  switch (spec.type) {
    case NetworkSpec::Type::complete: {
      Eigen::MatrixXd a = Eigen::MatrixXd::Ones(n, n);
      a.diagonal().setZero();
      return a;
    }
    case NetworkSpec::Type::graph:
      return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          spec.adjacency.data(), n, n);
    case NetworkSpec::Type::radius: {
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
      for (auto [i, j] : pairs_within(s.x, s.y, spec.rho)) a(i, j) = a(j, i) = 1.0;
      return a;
    }
  }
  return {};
}

Network::Network(const NetworkSpec& spec, std::size_t robots) : spec_(spec), robots_(robots) {
  if (spec_.type == NetworkSpec::Type::graph) set_from_adjacency();
  if (spec_.type == NetworkSpec::Type::complete) neighbors_.begin.assign(robots + 1, 0);
}

void Network::set_from_adjacency() {
  neighbors_ = {};
  neighbors_.begin.push_back(0);
  for (std::size_t i = 0; i < robots_; ++i) {
    for (std::size_t j = 0; j < robots_; ++j) {
      const double a = spec_.adjacency[i * robots_ + j];
      if (a == 0.0) continue;
      neighbors_.index.push_back(static_cast<std::uint32_t>(j));
      neighbors_.weight.push_back(a);
    }
    neighbors_.begin.push_back(static_cast<std::uint32_t>(neighbors_.index.size()));
  }
}

void Network::update(const State& s) {
  if (spec_.type != NetworkSpec::Type::radius) return;
  search_.find(s.x, s.y, spec_.rho, neighbors_, false);
}

void NeighborSearch::find(std::span<const double> x, std::span<const double> y, double rho, Neighbors& out,
                          bool sorted) {
  if (!(rho > 0.0)) throw std::invalid_argument("neighbour radius must be > 0");
  // ρ-disc neighbours through the grid, in the grid's order (no sorting: the rows are built by
  // counting), then each robot's row filled from the pairs
  const std::size_t n = x.size();
  grid_.build(x, y, rho);
  const double rho2 = rho * rho;
  pairs_.clear();
  grid_.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    if (dx * dx + dy * dy < rho2) pairs_.emplace_back(i, j);
  });
  std::vector<std::uint32_t>& begin = out.begin;
  begin.assign(n + 1, 0);
  for (auto [i, j] : pairs_) ++begin[i + 1], ++begin[j + 1];
  for (std::size_t i = 0; i < n; ++i) begin[i + 1] += begin[i];
  out.index.resize(2 * pairs_.size());
  out.weight.resize(2 * pairs_.size(), 1.0);  // every weight is 1: only new slots need writing
  fill_.assign(begin.begin(), begin.end() - 1);
  for (auto [i, j] : pairs_) {
    out.index[fill_[i]++] = j;
    out.index[fill_[j]++] = i;
  }
  if (sorted) sort_rows(out);
}

void sort_rows(Neighbors& rows) {
  for (std::size_t i = 0; i + 1 < rows.begin.size(); ++i)
    for (std::uint32_t a = rows.begin[i] + 1; a < rows.begin[i + 1]; ++a)
      for (std::uint32_t b = a; b > rows.begin[i] && rows.index[b - 1] > rows.index[b]; --b) {
        std::swap(rows.index[b - 1], rows.index[b]);
        std::swap(rows.weight[b - 1], rows.weight[b]);
      }
}

Neighbors neighbors(const State& state, double rho) {
  Neighbors out;
  NeighborSearch().find(state.x, state.y, rho, out, true);
  return out;
}

}  // namespace swarmbox
