// A network's graph analysis at any size: dense (spectral.cpp) for the lab's graphs and every
// digraph; sparse above kDenseSpectrumLimit robots, where an N×N matrix would cost minutes (its
// eigen-decomposition is O(N³)) and gigabytes.
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "spectrum_tidy.hpp"
#include "swarmbox/analysis/spectral.hpp"
#include "swarmbox/sim/adjacency.hpp"
#include "swarmbox/sim/network.hpp"

namespace swarmbox {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

struct Edge {
  int i, j;  // i < j
  double weight;
};

// (L − σI)⁻¹x for the shift-invert Lanczos: a sparse Cholesky (LDLᵀ, AMD ordering) of the
// Laplacian shifted to positive definite
class ShiftedLaplacianSolve {
 public:
  using Scalar = double;
  explicit ShiftedLaplacianSolve(const SparseMatrix& laplacian) : laplacian_(laplacian) {}
  Eigen::Index rows() const { return laplacian_.rows(); }
  Eigen::Index cols() const { return laplacian_.cols(); }
  void set_shift(double sigma) {
    SparseMatrix shifted = laplacian_;
    for (Eigen::Index k = 0; k < shifted.rows(); ++k) shifted.coeffRef(k, k) -= sigma;
    factor_.compute(shifted);
    if (factor_.info() != Eigen::Success) throw std::runtime_error("the shifted Laplacian did not factor");
  }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, rows()) = factor_.solve(Eigen::Map<const Eigen::VectorXd>(x, rows()));
  }

 private:
  const SparseMatrix& laplacian_;
  Eigen::SimplicialLDLT<SparseMatrix> factor_;
};

[[noreturn]] void did_not_converge(const char* what, Eigen::Index m) {
  throw std::runtime_error(std::string("the sparse eigensolver did not converge on the ") + what +
                           " eigenvalues of a component of " + std::to_string(m) + " robots");
}

// A connected component's smallest eigenvalues (its 0 first) and its largest, or all of them for a
// small one; `complete` says which.
std::vector<double> component_spectrum(const SparseMatrix& laplacian, bool& complete) {
  const Eigen::Index m = laplacian.rows();
  if (m <= static_cast<Eigen::Index>(kDenseComponent)) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(Eigen::MatrixXd(laplacian), Eigen::EigenvaluesOnly);
    const Eigen::VectorXd& ev = solver.eigenvalues();
    return {ev.data(), ev.data() + ev.size()};
  }
  complete = false;
  // Gershgorin: every eigenvalue lies in [0, 2 · the largest degree]
  double bound = 0.0;
  for (Eigen::Index k = 0; k < m; ++k) bound = std::max(bound, 2.0 * laplacian.coeff(k, k));
  const auto nev = static_cast<Eigen::Index>(kSparseSmallest);
  const Eigen::Index ncv = std::min<Eigen::Index>(m, std::max<Eigen::Index>(2 * nev + 1, 20));
  // the smallest: Lanczos on (L + s I)⁻¹, s a millionth of the spectrum's width (L is singular)
  ShiftedLaplacianSolve shift_solve(laplacian);
  Spectra::SymEigsShiftSolver<ShiftedLaplacianSolve> smallest(shift_solve, nev, ncv, -1e-6 * bound);
  smallest.init();
  smallest.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12, Spectra::SortRule::SmallestAlge);
  if (smallest.info() != Spectra::CompInfo::Successful) did_not_converge("smallest", m);
  // the largest: Lanczos on L
  Spectra::SparseSymMatProd<double> product(laplacian);
  Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> largest(product, 1, std::min<Eigen::Index>(m, 20));
  largest.init();
  largest.compute(Spectra::SortRule::LargestAlge, 1000, 1e-12);
  if (largest.info() != Spectra::CompInfo::Successful) did_not_converge("largest", m);
  const Eigen::VectorXd low = smallest.eigenvalues();  // by value: keep it before reading it
  std::vector<double> values(low.data(), low.data() + low.size());
  values.push_back(largest.eigenvalues()[0]);
  return values;
}

// Components by a walk over the edges, each sorted, listed by their smallest member.
std::vector<std::vector<int>> components_of(std::size_t n, const std::vector<std::vector<int>>& adjacent) {
  std::vector<char> seen(n, 0);
  std::vector<std::vector<int>> components;
  for (std::size_t s = 0; s < n; ++s) {
    if (seen[s]) continue;
    std::vector<int> members{static_cast<int>(s)};
    seen[s] = 1;
    for (std::size_t k = 0; k < members.size(); ++k)
      for (int j : adjacent[static_cast<std::size_t>(members[k])])
        if (!seen[static_cast<std::size_t>(j)]) seen[static_cast<std::size_t>(j)] = 1, members.push_back(j);
    std::sort(members.begin(), members.end());
    components.push_back(std::move(members));
  }
  return components;
}

GraphAnalysis sparse_undirected(std::size_t n, const std::vector<Edge>& edges) {
  GraphAnalysis g;
  g.n = n;
  std::vector<std::vector<int>> adjacent(n);
  for (const Edge& e : edges) {
    adjacent[static_cast<std::size_t>(e.i)].push_back(e.j);
    adjacent[static_cast<std::size_t>(e.j)].push_back(e.i);
  }
  g.components = components_of(n, adjacent);
  // each component's Laplacian on its own: L is block-diagonal over them
  std::vector<int> component(n), local(n);
  for (std::size_t c = 0; c < g.components.size(); ++c)
    for (std::size_t k = 0; k < g.components[c].size(); ++k) {
      component[static_cast<std::size_t>(g.components[c][k])] = static_cast<int>(c);
      local[static_cast<std::size_t>(g.components[c][k])] = static_cast<int>(k);
    }
  std::vector<std::vector<Eigen::Triplet<double>>> entries(g.components.size());
  for (const Edge& e : edges) {
    auto& t = entries[static_cast<std::size_t>(component[static_cast<std::size_t>(e.i)])];
    const int a = local[static_cast<std::size_t>(e.i)], b = local[static_cast<std::size_t>(e.j)];
    t.insert(t.end(), {{a, b, -e.weight}, {b, a, -e.weight}, {a, a, e.weight}, {b, b, e.weight}});
  }
  for (std::size_t c = 0; c < g.components.size(); ++c) {
    const auto m = static_cast<Eigen::Index>(g.components[c].size());
    if (m == 1) {
      g.eigenvalues.emplace_back(0.0, 0.0);
      continue;
    }
    SparseMatrix laplacian(m, m);
    laplacian.setFromTriplets(entries[c].begin(), entries[c].end());  // duplicates add: the degrees
    for (double l : component_spectrum(laplacian, g.spectrum_complete)) g.eigenvalues.emplace_back(l, 0.0);
  }
  detail::tidy_spectrum(g.eigenvalues);
  g.algebraic_connectivity = n > 1 ? g.eigenvalues[1].real() : 0.0;
  g.largest_eigenvalue = g.eigenvalues.back().real();
  if (g.components.size() == 1) {
    g.roots = g.components[0];
    g.consensus_weights = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(n), 1.0 / static_cast<double>(n));
  }
  g.spanning_tree = !g.roots.empty();
  return g;
}

// K_N: L = N·I − 11ᵀ, eigenvalues 0 and N (N − 1 times), exactly; the matrices when they are
// small enough to keep
GraphAnalysis complete_graph(std::size_t n, bool matrices) {
  GraphAnalysis g;
  g.n = n;
  if (matrices) {
    const auto m = static_cast<Eigen::Index>(n);
    g.adjacency = Eigen::MatrixXd::Ones(m, m) - Eigen::MatrixXd::Identity(m, m);
    g.degree = static_cast<double>(n - 1) * Eigen::MatrixXd::Identity(m, m);
    g.laplacian = g.degree - g.adjacency;
  }
  const double big = static_cast<double>(n);
  g.eigenvalues.assign(n, {big, 0.0});
  g.eigenvalues[0] = 0.0;
  g.algebraic_connectivity = n > 1 ? big : 0.0;
  g.largest_eigenvalue = n > 1 ? big : 0.0;
  std::vector<int> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = static_cast<int>(i);
  g.components = {all};
  g.roots = all;
  g.spanning_tree = true;
  g.consensus_weights = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(n), 1.0 / big);
  return g;
}

}  // namespace

GraphAnalysis analyze_network(const NetworkSpec& spec, const State& s, std::size_t dense_limit) {
  const std::size_t n = s.size();
  // everyone hears everyone: the spectrum is known exactly, at any size
  if (spec.type == NetworkSpec::Type::complete && n > 0) return complete_graph(n, n <= dense_limit);
  if (n <= dense_limit || spec.directed || n == 0) return analyze_graph(adjacency_matrix(spec, s), spec.directed);
  std::vector<Edge> edges;
  switch (spec.type) {
    case NetworkSpec::Type::complete:
      break;  // above
    case NetworkSpec::Type::radius:
      for (auto [i, j] : pairs_within(s.x, s.y, spec.rho)) edges.push_back({static_cast<int>(i), static_cast<int>(j), 1.0});
      break;
    case NetworkSpec::Type::graph:
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
          if (const double a = spec.adjacency[i * n + j]; a > 0.0)
            edges.push_back({static_cast<int>(i), static_cast<int>(j), a});
      break;
  }
  return sparse_undirected(n, edges);
}

}  // namespace swarmbox
