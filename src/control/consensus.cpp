#include "swarmbox/control/consensus.hpp"

#include <Eigen/Sparse>

#include "swarmbox/control/potential.hpp"

namespace swarmbox {
namespace {

// u_i = k Σ_j a_ij (p_j − p_i)
void sum_form(double k, const State& s, const Network& net, Controls& u) {
  const std::size_t n = s.size();
  if (net.complete()) {
    // Σ_{j≠i} (p_j − p_i) = Σ_j p_j − N p_i
    double sx = 0.0, sy = 0.0;
    for (std::size_t j = 0; j < n; ++j) sx += s.x[j], sy += s.y[j];
    const double N = static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) {
      u.ux[i] = k * (sx - N * s.x[i]);
      u.uy[i] = k * (sy - N * s.y[i]);
    }
    return;
  }
  const Neighbors& nb = net.neighbors();
  for (std::size_t i = 0; i < n; ++i) {
    double ax = 0.0, ay = 0.0;
    for (std::uint32_t e = nb.begin[i]; e < nb.begin[i + 1]; ++e) {
      const std::uint32_t j = nb.index[e];
      ax += nb.weight[e] * (s.x[j] - s.x[i]);
      ay += nb.weight[e] * (s.y[j] - s.y[i]);
    }
    u.ux[i] = k * ax;
    u.uy[i] = k * ay;
  }
}

// U = −k L P, with L = D − A built from the same neighbour lists (dense N×N for a complete network)
void laplacian_form(double k, const State& s, const Network& net, Controls& u) {
  const auto n = static_cast<Eigen::Index>(s.size());
  Eigen::MatrixX2d P(n, 2);
  for (Eigen::Index i = 0; i < n; ++i)
    P(i, 0) = s.x[static_cast<std::size_t>(i)], P(i, 1) = s.y[static_cast<std::size_t>(i)];
  Eigen::MatrixX2d U;
  if (net.complete()) {
    Eigen::MatrixXd L = -Eigen::MatrixXd::Ones(n, n);
    L.diagonal().setConstant(static_cast<double>(n - 1));
    U = -k * (L * P);
  } else {
    const Neighbors& nb = net.neighbors();
    std::vector<Eigen::Triplet<double>> entries;
    for (Eigen::Index i = 0; i < n; ++i) {
      double degree = 0.0;
      for (std::uint32_t e = nb.begin[static_cast<std::size_t>(i)]; e < nb.begin[static_cast<std::size_t>(i) + 1];
           ++e) {
        entries.emplace_back(i, nb.index[e], -nb.weight[e]);
        degree += nb.weight[e];
      }
      entries.emplace_back(i, i, degree);
    }
    Eigen::SparseMatrix<double, Eigen::RowMajor> L(n, n);
    L.setFromTriplets(entries.begin(), entries.end());
    U = -k * (L * P);
  }
  for (Eigen::Index i = 0; i < n; ++i)
    u.ux[static_cast<std::size_t>(i)] = U(i, 0), u.uy[static_cast<std::size_t>(i)] = U(i, 1);
}

// u_i += −β ∇U_rep(p_i − p_j) for each j that i hears
void add_repulsion(const RobotRepulsionSpec& r, const State& s, const Network& net, Controls& u) {
  const std::size_t n = s.size();
  auto push = [&](std::size_t i, std::size_t j) {
    const Vec2 g = repulsive_gradient(r.potential, r.beta, s.position(i) - s.position(j));
    u.ux[i] -= g.x;
    u.uy[i] -= g.y;
  };
  if (net.complete()) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) push(i, j);
    return;
  }
  const Neighbors& nb = net.neighbors();
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t e = nb.begin[i]; e < nb.begin[i + 1]; ++e) push(i, nb.index[e]);
}

}  // namespace

void consensus_controls(const ConsensusSpec& spec, const State& s, const Network& net, Controls& u) {
  if (spec.form == ConsensusSpec::Form::sum)
    sum_form(spec.gain, s, net, u);
  else
    laplacian_form(spec.gain, s, net, u);
  if (spec.repulsion.beta > 0.0) add_repulsion(spec.repulsion, s, net, u);
}

}  // namespace swarmbox
