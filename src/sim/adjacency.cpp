#include "swarmbox/sim/adjacency.hpp"

#include "swarmbox/sim/network.hpp"

namespace swarmbox {

Eigen::MatrixXd adjacency_matrix(const NetworkSpec& spec, const State& s) {
  const auto n = static_cast<Eigen::Index>(s.size());
  switch (spec.type) {
    case NetworkSpec::Type::complete: {
      Eigen::MatrixXd a = Eigen::MatrixXd::Ones(n, n);
      a.diagonal().setZero();
      return a;
    }
    case NetworkSpec::Type::graph: {
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
      for (Eigen::Index i = 0; i < n; ++i)
        for (std::uint32_t k = spec.heard_begin[static_cast<std::size_t>(i)]; k < spec.heard_begin[static_cast<std::size_t>(i) + 1]; ++k)
          a(i, spec.heard[k]) = spec.heard_weight[k];
      return a;
    }
    case NetworkSpec::Type::radius: {
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
      for (auto [i, j] : pairs_within(s.x, s.y, spec.rho)) a(i, j) = a(j, i) = 1.0;
      return a;
    }
  }
  return {};
}

}  // namespace swarmbox
