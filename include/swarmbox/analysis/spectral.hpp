#pragma once
// The graph theory behind consensus: degree and Laplacian matrices, the Laplacian's spectrum,
// connectivity, and what they predict — where the robots meet, and how fast.
#include <Eigen/Core>  // the matrix types only: the solvers are spectral.cpp's
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "swarmbox/state.hpp"
#include "swarmbox/vec2.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

struct GraphAnalysis {
  std::size_t n = 0;
  bool directed = false;
  /// A; D = diag(Σ_j a_ij); L = D − A — from the dense analysis only (empty in the sparse one)
  Eigen::MatrixXd adjacency, degree, laplacian;
  std::vector<std::complex<double>> eigenvalues;  ///< of L, by real part, then imaginary part
  /// false: `eigenvalues` holds each large component's smallest kSparseSmallest and its largest,
  /// from a sparse solver (all of the small components'); true: all N
  bool spectrum_complete = true;
  double largest_eigenvalue = 0.0;  ///< λ_N: the largest real part, known in either case
  /// λ₂: the second-smallest real part of L's eigenvalues (0 for N = 1)
  double algebraic_connectivity = 0.0;
  /// undirected: connected components; directed: strongly connected components. Each sorted,
  /// listed by their smallest member.
  std::vector<std::vector<int>> components;
  /// directed: the robots every other robot hears through some chain (the spanning tree's
  /// possible roots); empty when there is no rooted spanning tree. Undirected: all, if connected.
  std::vector<int> roots;
  bool spanning_tree = false;  ///< undirected: connected
  /// wᵀL = 0, Σw = 1, when the zero eigenvalue is simple: the weights of the consensus point
  std::optional<Eigen::VectorXd> consensus_weights;
};

/// Analyzes the graph of adjacency A (a_ij: i hears j), densely: the full spectrum.
GraphAnalysis analyze_graph(const Eigen::MatrixXd& adjacency, bool directed);

/// Up to this many robots (and for every digraph) a network is analyzed densely, its spectrum in
/// full, as the lab shows it; above, sparsely: components from the edges, each large component's
/// smallest eigenvalues by shift-invert Lanczos and its largest by Lanczos (Spectra), a small one's
/// densely. A complete network's is in closed form (0 and N) at any size.
inline constexpr std::size_t kDenseSpectrumLimit = 1000;
/// The smallest eigenvalues found of each large component in the sparse analysis (its 0 among them).
inline constexpr std::size_t kSparseSmallest = 6;
/// In the sparse analysis, components up to this size are decomposed densely (all their eigenvalues).
inline constexpr std::size_t kDenseComponent = 128;

/// Analyzes a network at a state (a radius network's graph at those positions): densely up to
/// `dense_limit` robots, sparsely above (see kDenseSpectrumLimit).
GraphAnalysis analyze_network(const NetworkSpec& network, const State& state,
                              std::size_t dense_limit = kDenseSpectrumLimit);

struct ConsensusPrediction {
  enum class Kind {
    point,          ///< all meet at one point
    per_component,  ///< an undirected graph in pieces: each piece meets at its own mean
    none,           ///< a digraph without a rooted spanning tree: no consensus
  };
  Kind kind = Kind::none;
  std::vector<Vec2> points;              ///< one, or one per component
  std::vector<std::vector<int>> groups;  ///< the robots meeting at each point
  /// the slowest decay rate of the continuous protocol, k · min Re λ over the non-zero eigenvalues [1/s]
  double rate_continuous = 0.0;
  /// the discrete protocol's per-step factor, max |1 − dt·k·λ| over the non-zero eigenvalues
  double step_factor = 0.0;
  /// the same as a rate, −ln(step_factor)/dt [1/s]: what a run with this dt measures
  double rate_discrete = 0.0;
  /// dt·k·λ_max < 2 (for real spectra): the discrete protocol converges
  bool stable = true;
  double dt_bound = 0.0;  ///< 2 / (k·max Re λ) [s]
  std::string explanation;
};

ConsensusPrediction predict_consensus(const GraphAnalysis& graph, const std::vector<Vec2>& initial, double gain,
                                      double dt);

}  // namespace swarmbox
