// A network's graph analysis at any size: dense (spectral.cpp) for the lab's graphs and every
// digraph; sparse above kDenseSpectrumLimit robots, where an N×N matrix would cost minutes (its
// eigen-decomposition is O(N³)) and gigabytes.
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <optional>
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

// (A − σI)⁻¹x for the shift-invert Lanczos, A a component's Laplacian L or its mirror cI − L, by
// a sparse Cholesky (LDLᵀ, AMD ordering). For L the null vector 1 is known exactly and projected
// out rather than found: the shift can then sit far below λ₂ however small λ₂ is (a path of
// 100,000 robots: 1e-9), and the eigenvalues Lanczos looks for stay well apart.
class ShiftSolve {
 public:
  using Scalar = double;
  ShiftSolve(const SparseMatrix& matrix, bool project_ones) : matrix_(matrix), project_(project_ones) {}
  Eigen::Index rows() const { return matrix_.rows(); }
  Eigen::Index cols() const { return matrix_.cols(); }
  void set_shift(double sigma) {
    SparseMatrix shifted = matrix_;
    for (Eigen::Index k = 0; k < shifted.rows(); ++k) shifted.coeffRef(k, k) -= sigma;
    factor_.compute(shifted);
    if (factor_.info() != Eigen::Success) throw std::runtime_error("the shifted Laplacian did not factor");
  }
  void perform_op(const double* x, double* y) const {
    const Eigen::Map<const Eigen::VectorXd> in(x, rows());
    Eigen::Map<Eigen::VectorXd> out(y, rows());
    if (!project_) {
      out = factor_.solve(in);
      return;
    }
    out = factor_.solve((in.array() - in.mean()).matrix());
    out.array() -= out.mean();
  }

 private:
  const SparseMatrix& matrix_;
  bool project_;
  Eigen::SimplicialLDLT<SparseMatrix> factor_;
};

// Lanczos subspace sizes tried in turn: more vectors converge where fewer did not
constexpr Eigen::Index kLanczosVectors[] = {20, 60, 160};
// a component this small is solved densely when Lanczos does not converge (O(m³): seconds)
constexpr Eigen::Index kDenseFallback = 3000;

// A connected component's whole spectrum: its one zero exact, the rest as the solver gives them
std::vector<double> dense_spectrum(const SparseMatrix& laplacian) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(Eigen::MatrixXd(laplacian), Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& ev = solver.eigenvalues();
  std::vector<double> values(ev.data(), ev.data() + ev.size());
  values.front() = 0.0;
  return values;
}

[[noreturn]] void did_not_converge(const char* what, Eigen::Index m) {
  throw std::runtime_error(std::string("the sparse eigensolver did not converge on the ") + what +
                           " eigenvalues of a component of " + std::to_string(m) + " robots, with up to " +
                           std::to_string(kLanczosVectors[2]) + " Lanczos vectors");
}

// The `nev` smallest eigenvalues of a positive semidefinite A (of those orthogonal to 1 when
// `project_ones`), ascending, by shift-invert Lanczos below `sigma` < 0; nothing when it fails
std::optional<std::vector<double>> lowest(const SparseMatrix& a, Eigen::Index nev, double sigma, bool project_ones) {
  const Eigen::Index m = a.rows();
  ShiftSolve op(a, project_ones);
  for (const Eigen::Index vectors : kLanczosVectors) {
    const Eigen::Index ncv = std::min<Eigen::Index>(m - 1, std::max<Eigen::Index>(2 * nev + 1, vectors));
    if (ncv <= nev) break;
    Spectra::SymEigsShiftSolver<ShiftSolve> solver(op, nev, ncv, sigma);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, 3000, 1e-10, Spectra::SortRule::SmallestAlge);
    if (solver.info() != Spectra::CompInfo::Successful) continue;
    const Eigen::VectorXd values = solver.eigenvalues();  // by value: keep it before reading it
    return std::vector<double>(values.data(), values.data() + values.size());
  }
  return std::nullopt;
}

// The largest eigenvalue by a plain Lanczos on L, given a hundred restarts: quick where it stands
// apart (a crowd, a star), nothing where it sits in a cluster (a path's, just below 4)
std::optional<double> quick_largest(const SparseMatrix& laplacian) {
  Spectra::SparseSymMatProd<double> product(laplacian);
  Spectra::SymEigsSolver<Spectra::SparseSymMatProd<double>> solver(product, 1,
                                                                    std::min<Eigen::Index>(laplacian.rows(), 20));
  solver.init();
  solver.compute(Spectra::SortRule::LargestAlge, 100, 1e-10);
  if (solver.info() != Spectra::CompInfo::Successful) return std::nullopt;
  return solver.eigenvalues()[0];
}

// A connected component's smallest eigenvalues (its 0 first) and its largest, or all of them for a
// small one; `complete` says which. The smallest by shift-invert Lanczos on L; the largest by a
// plain Lanczos, else as the smallest of the mirror cI − L (c ≥ every eigenvalue, by Gershgorin)
// by shift-invert, where a plain Lanczos crawls through a cluster. More vectors where fewer did
// not converge, then a dense solve for a component that fits one.
std::vector<double> component_spectrum(const SparseMatrix& laplacian, bool& complete) {
  const Eigen::Index m = laplacian.rows();
  if (m <= static_cast<Eigen::Index>(kDenseComponent)) return dense_spectrum(laplacian);
  double bound = 0.0, lightest = INFINITY;
  for (Eigen::Index k = 0; k < laplacian.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(laplacian, k); it; ++it) {
      if (it.row() == it.col()) bound = std::max(bound, 2.0 * it.value());
      if (it.row() != it.col() && it.value() < 0.0) lightest = std::min(lightest, -it.value());
    }
  // Mohar: a connected graph's λ₂ ≥ 4 w / (m · diameter) ≥ 4 w / m², w its lightest edge; the
  // shift sits well below that, and below the mirror's smallest too (which may be 0: an even cycle)
  const double sigma = -0.1 * 4.0 * lightest / (static_cast<double>(m) * static_cast<double>(m));
  const auto nev = static_cast<Eigen::Index>(kSparseSmallest);
  const std::optional<std::vector<double>> low = lowest(laplacian, nev - 1, sigma, true);
  std::optional<double> high = low ? quick_largest(laplacian) : std::nullopt;
  if (low && !high) {
    SparseMatrix mirror = -laplacian;
    for (Eigen::Index k = 0; k < m; ++k) mirror.coeffRef(k, k) += bound;
    if (const auto top = lowest(mirror, 1, sigma, false)) high = bound - top->front();
  }
  if (!low || !high) {
    if (m <= kDenseFallback) return dense_spectrum(laplacian);
    did_not_converge(low ? "largest" : "smallest", m);
  }
  complete = false;
  std::vector<double> values{0.0};
  values.insert(values.end(), low->begin(), low->end());
  values.push_back(*high);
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
  detail::tidy_spectrum(g.eigenvalues, false);  // each component's zero is exact, its others positive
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
    case NetworkSpec::Type::graph:  // undirected: each edge once, from its lower end
      for (std::size_t i = 0; i < n; ++i)
        for (std::uint32_t k = spec.heard_begin[i]; k < spec.heard_begin[i + 1]; ++k)
          if (spec.heard[k] > i) edges.push_back({static_cast<int>(i), static_cast<int>(spec.heard[k]), spec.heard_weight[k]});
      break;
  }
  return sparse_undirected(n, edges);
}

}  // namespace swarmbox
