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

}  // namespace swarmbox
