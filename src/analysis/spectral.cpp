#include "swarmbox/analysis/spectral.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "spectrum_tidy.hpp"

namespace swarmbox {
namespace {

std::vector<std::vector<int>> connected_components(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  std::vector<int> label(n, -1);
  std::vector<std::vector<int>> components;
  for (int s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    std::vector<int> stack{s}, members;
    label[s] = static_cast<int>(components.size());
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      members.push_back(i);
      for (int j = 0; j < n; ++j)
        if ((a(i, j) > 0 || a(j, i) > 0) && label[j] < 0) label[j] = label[s], stack.push_back(j);
    }
    std::sort(members.begin(), members.end());
    components.push_back(members);
  }
  return components;
}

// Tarjan's strongly connected components, on i → j when i hears j
std::vector<std::vector<int>> strong_components(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  std::vector<int> index(n, -1), low(n, 0), stack;
  std::vector<char> on_stack(n, 0);
  std::vector<std::vector<int>> components;
  int counter = 0;
  std::function<void(int)> visit = [&](int v) {
    index[v] = low[v] = counter++;
    stack.push_back(v);
    on_stack[v] = 1;
    for (int w = 0; w < n; ++w) {
      if (a(v, w) <= 0 || w == v) continue;
      if (index[w] < 0) {
        visit(w);
        low[v] = std::min(low[v], low[w]);
      } else if (on_stack[w]) {
        low[v] = std::min(low[v], index[w]);
      }
    }
    if (low[v] != index[v]) return;
    std::vector<int> members;
    int w;
    do {
      w = stack.back();
      stack.pop_back();
      on_stack[w] = 0;
      members.push_back(w);
    } while (w != v);
    std::sort(members.begin(), members.end());
    components.push_back(members);
  };
  for (int v = 0; v < n; ++v)
    if (index[v] < 0) visit(v);
  std::sort(components.begin(), components.end());
  return components;
}

// The robots that every robot hears through a chain i → … → r (i hears …, … hears r).
std::vector<int> roots_of(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  std::vector<int> roots;
  for (int r = 0; r < n; ++r) {
    // who reaches r: walk the edges backwards from r
    std::vector<char> reaches(n, 0);
    std::vector<int> stack{r};
    reaches[r] = 1;
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      for (int i = 0; i < n; ++i)
        if (a(i, j) > 0 && !reaches[i]) reaches[i] = 1, stack.push_back(i);
    }
    if (std::all_of(reaches.begin(), reaches.end(), [](char c) { return c != 0; })) roots.push_back(r);
  }
  return roots;
}

Vec2 weighted_point(const std::vector<Vec2>& p, const std::vector<int>& members) {
  Vec2 sum;
  for (int i : members) sum += p[static_cast<std::size_t>(i)];
  return (1.0 / static_cast<double>(members.size())) * sum;
}

}  // namespace

GraphAnalysis analyze_graph(const Eigen::MatrixXd& a, bool directed) {
  GraphAnalysis g;
  g.n = static_cast<std::size_t>(a.rows());
  g.directed = directed;
  g.adjacency = a;
  // D_ii = Σ_j a_ij, L = D − A
  g.degree = a.rowwise().sum().asDiagonal();
  g.laplacian = g.degree - a;
  if (g.n == 0) return g;

  if (directed) {
    Eigen::EigenSolver<Eigen::MatrixXd> solver(g.laplacian, false);
    for (Eigen::Index k = 0; k < solver.eigenvalues().size(); ++k) g.eigenvalues.push_back(solver.eigenvalues()[k]);
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(g.laplacian, Eigen::EigenvaluesOnly);
    for (Eigen::Index k = 0; k < solver.eigenvalues().size(); ++k)
      g.eigenvalues.emplace_back(solver.eigenvalues()[k], 0.0);
  }
  detail::tidy_spectrum(g.eigenvalues);
  g.algebraic_connectivity = g.n > 1 ? g.eigenvalues[1].real() : 0.0;
  for (const auto& l : g.eigenvalues) g.largest_eigenvalue = std::max(g.largest_eigenvalue, l.real());

  if (directed) {
    g.components = strong_components(a);
    g.roots = roots_of(a);
  } else {
    g.components = connected_components(a);
    if (g.components.size() == 1) g.roots = g.components[0];
  }
  g.spanning_tree = !g.roots.empty();

  // the left null vector: wᵀL = 0, normalized to Σw = 1. Undirected and connected: 1ᵀL = 0, the
  // mean. Otherwise the right singular vector of Lᵀ for its smallest singular value (rank N − 1
  // exactly when a rooted spanning tree exists).
  if (g.spanning_tree && !directed) {
    g.consensus_weights = Eigen::VectorXd::Constant(a.rows(), 1.0 / static_cast<double>(g.n));
  } else if (g.spanning_tree) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(g.laplacian.transpose(), Eigen::ComputeFullV);
    const Eigen::VectorXd w = svd.matrixV().col(a.rows() - 1);
    if (std::abs(w.sum()) > 1e-12) g.consensus_weights = w / w.sum();
  }
  return g;
}

ConsensusPrediction predict_consensus(const GraphAnalysis& g, const std::vector<Vec2>& p, double gain, double dt) {
  ConsensusPrediction c;
  std::ostringstream why;
  if (g.spanning_tree && g.consensus_weights) {
    c.kind = ConsensusPrediction::Kind::point;
    Vec2 point;
    for (std::size_t i = 0; i < g.n; ++i) point += (*g.consensus_weights)[static_cast<Eigen::Index>(i)] * p[i];
    c.points = {point};
    std::vector<int> all(g.n);
    for (std::size_t i = 0; i < g.n; ++i) all[i] = static_cast<int>(i);
    c.groups = {all};
    if (g.directed)
      why << "a rooted spanning tree exists: all meet at the initial positions weighted by the left null vector of L";
    else
      why << "connected: all meet at the mean of the initial positions";
  } else if (!g.directed) {
    c.kind = ConsensusPrediction::Kind::per_component;
    c.groups = g.components;
    for (const auto& members : g.components) c.points.push_back(weighted_point(p, members));
    why << g.components.size() << " components: each meets at the mean of its own initial positions";
  } else {
    c.kind = ConsensusPrediction::Kind::none;
    std::vector<int> all(g.n);
    for (std::size_t i = 0; i < g.n; ++i) all[i] = static_cast<int>(i);
    c.groups = {all};
    why << "no rooted spanning tree (no robot is heard by all, even through others): no consensus";
  }
  c.explanation = why.str();

  // rates from the non-zero eigenvalues
  double slowest = INFINITY, factor = 0.0, largest = 0.0;
  for (const auto& l : g.eigenvalues) {
    if (l.real() == 0.0 && l.imag() == 0.0) continue;
    slowest = std::min(slowest, gain * l.real());
    factor = std::max(factor, std::abs(1.0 - dt * gain * l));
    largest = std::max(largest, gain * l.real());
  }
  // a digraph's repeated slowest eigenvalue may be defective: the decay then carries a factor t^(m−1)
  // (complex conjugates share a real part but are distinct: compare the values themselves)
  std::complex<double> slowest_value;
  for (const auto& l : g.eigenvalues)
    if ((l.real() != 0.0 || l.imag() != 0.0) && gain * l.real() == slowest) {
      slowest_value = l;
      break;
    }
  int repeats = 0;
  for (const auto& l : g.eigenvalues)
    if ((l.real() != 0.0 || l.imag() != 0.0) &&
        std::abs(l - slowest_value) < 1e-6 * std::max(1.0, std::abs(slowest_value)))
      ++repeats;
  if (g.directed && repeats > 1 && std::isfinite(slowest) && c.kind != ConsensusPrediction::Kind::none)
    c.explanation += "; the slowest eigenvalue is repeated " + std::to_string(repeats) +
                     " times, so the decay may carry a polynomial factor (a Jordan block) and a rate measured over a "
                     "finite window falls below the prediction";
  if (std::isfinite(slowest)) {
    c.rate_continuous = slowest;
    c.step_factor = factor;
    c.rate_discrete = factor > 0 ? -std::log(factor) / dt : INFINITY;
    c.stable = factor < 1.0;
    c.dt_bound = 2.0 / largest;
  }
  return c;
}

}  // namespace swarmbox
