// The sparse graph analysis of big networks against the dense one (forced onto small networks) and
// against theory: components, λ₂, the spectrum's ends, and what consensus predicts from them.
#include <doctest/doctest.h>


#include "support.hpp"
#include "swarmbox/analysis/spectral.hpp"
#include "swarmbox/sim/adjacency.hpp"

using namespace swarmbox;
using namespace swarmbox::testing;

namespace {

// N robots drawn uniformly in a square of side `side`, on a radius network of ρ
World radius_world(std::size_t n, double side, double rho, const std::string& network = "") {
  const std::string yaml = "name: r\nseed: 7\ntime: {dt: 0.01, duration: 1}\nphysics: euler\nrobots:\n"
                           "  - {model: single_integrator, radius: 0, count: " +
                           std::to_string(n) + ", position: {uniform: {min: [0, 0], max: [" + std::to_string(side) +
                           ", " + std::to_string(side) + "]}}}\nnetwork: " +
                           (network.empty() ? "{type: radius, rho: " + std::to_string(rho) + "}" : network) +
                           "\ncontroller: {type: consensus}\n";
  return world_from_yaml(yaml, "r.yaml");
}

void check_against_dense(const World& world) {
  const State s0 = initial_state(world);
  const GraphAnalysis dense = analyze_graph(adjacency_matrix(*world.network, s0), false);
  const GraphAnalysis sparse = analyze_network(*world.network, s0, 0);
  CHECK(dense.spectrum_complete);
  CHECK(sparse.components == dense.components);
  CHECK(sparse.spanning_tree == dense.spanning_tree);
  CHECK(sparse.roots == dense.roots);
  CHECK(sparse.algebraic_connectivity == doctest::Approx(dense.algebraic_connectivity).epsilon(1e-9));
  CHECK(sparse.largest_eigenvalue == doctest::Approx(dense.largest_eigenvalue).epsilon(1e-9));
  CHECK(sparse.adjacency.size() == 0);  // no N×N matrix
  // every eigenvalue the sparse analysis lists is one of the dense spectrum's
  for (const auto& l : sparse.eigenvalues) {
    double closest = INFINITY;
    for (const auto& d : dense.eigenvalues) closest = std::min(closest, std::abs(l - d));
    CHECK(closest < 1e-8 * std::max(1.0, dense.largest_eigenvalue));
  }
  // and so is what consensus predicts from them
  std::vector<Vec2> p(s0.size());
  for (std::size_t i = 0; i < s0.size(); ++i) p[i] = s0.position(i);
  const ConsensusPrediction a = predict_consensus(dense, p, 1.0, 0.01), b = predict_consensus(sparse, p, 1.0, 0.01);
  CHECK(a.kind == b.kind);
  REQUIRE(a.points.size() == b.points.size());
  for (std::size_t k = 0; k < a.points.size(); ++k) CHECK(norm(a.points[k] - b.points[k]) < 1e-12);
  CHECK(b.rate_continuous == doctest::Approx(a.rate_continuous).epsilon(1e-9));
  CHECK(b.step_factor == doctest::Approx(a.step_factor).epsilon(1e-12));
  CHECK(b.dt_bound == doctest::Approx(a.dt_bound).epsilon(1e-9));
}

}  // namespace

TEST_CASE("the sparse analysis of a connected radius network agrees with the dense one") {
  // one component of 500 robots: shift-invert Lanczos for the smallest, Lanczos for the largest
  const World world = radius_world(500, 10.0, 1.6);
  const GraphAnalysis sparse = analyze_network(*world.network, initial_state(world), 0);
  REQUIRE(sparse.components.size() == 1);
  CHECK_FALSE(sparse.spectrum_complete);
  CHECK(sparse.eigenvalues.size() == kSparseSmallest + 1);
  CHECK(sparse.eigenvalues[0] == std::complex<double>(0.0, 0.0));
  CHECK(sparse.algebraic_connectivity > 0.0);
  check_against_dense(world);
}

TEST_CASE("the sparse analysis of a network in pieces: a big component, small ones and lone robots") {
  // sparse enough to break: components of every size, most of them below the dense-component size
  const World world = radius_world(700, 30.0, 1.5);
  const GraphAnalysis sparse = analyze_network(*world.network, initial_state(world), 0);
  std::size_t lone = 0, big = 0;
  for (const auto& c : sparse.components) lone += c.size() == 1, big += c.size() > kDenseComponent;
  CHECK(sparse.components.size() > 10);
  CHECK(lone > 0);
  CHECK(big == 1);
  CHECK(sparse.algebraic_connectivity == 0.0);  // disconnected: λ₂ = 0
  check_against_dense(world);
  // a hundred small pieces, each decomposed whole
  check_against_dense(radius_world(700, 40.0, 1.5));
}

TEST_CASE("a big complete graph's spectrum is 0 and N, in closed form; an explicit graph's edges are read") {
  const World world = radius_world(3000, 1.0, 0.0, "{type: complete}");
  const GraphAnalysis g = analyze_network(*world.network, initial_state(world));
  CHECK(g.spectrum_complete);
  REQUIRE(g.eigenvalues.size() == 3000);
  CHECK(g.eigenvalues[0] == std::complex<double>(0.0, 0.0));
  CHECK(g.eigenvalues[1] == std::complex<double>(3000.0, 0.0));
  CHECK(g.algebraic_connectivity == 3000.0);
  CHECK(g.largest_eigenvalue == 3000.0);
  CHECK(g.components.size() == 1);
  CHECK(g.adjacency.size() == 0);  // no 3000×3000 matrices
  // at a size the dense analysis takes: the same, and the matrices
  const World small = radius_world(150, 1.0, 0.0, "{type: complete}");
  const GraphAnalysis closed = analyze_network(*small.network, initial_state(small));
  const GraphAnalysis dense = analyze_graph(adjacency_matrix(*small.network, initial_state(small)), false);
  CHECK(closed.algebraic_connectivity == doctest::Approx(dense.algebraic_connectivity).epsilon(1e-12));
  CHECK(closed.largest_eigenvalue == doctest::Approx(dense.largest_eigenvalue).epsilon(1e-12));
  CHECK(closed.laplacian == dense.laplacian);
  CHECK(closed.degree == dense.degree);
  CHECK(closed.components == dense.components);
  CHECK(*closed.consensus_weights == *dense.consensus_weights);
  // an explicit undirected graph (the path P_N) goes through its edges: λ₂ = 2 − 2 cos(π/N)
  const World path = radius_world(200, 1.0, 0.0, "{type: graph, named: path}");
  const GraphAnalysis p = analyze_network(*path.network, initial_state(path), 0);
  CHECK(p.algebraic_connectivity == doctest::Approx(2.0 - 2.0 * std::cos(M_PI / 200.0)).epsilon(1e-9));
  CHECK(p.largest_eigenvalue == doctest::Approx(2.0 + 2.0 * std::cos(M_PI / 200.0)).epsilon(1e-9));
  check_against_dense(path);
}

TEST_CASE("the shipped 10,000-robot radius network analyzes sparsely, the same each time") {
  const World world = lab_world("flocking_swarm_10000.yaml");
  const State s0 = initial_state(world);
  const GraphAnalysis a = analyze_network(*world.network, s0), b = analyze_network(*world.network, s0);
  CHECK_FALSE(a.spectrum_complete);
  CHECK(a.n == 10000);
  CHECK(a.components.size() == 1);
  CHECK(a.algebraic_connectivity > 0.0);
  CHECK(a.algebraic_connectivity < a.largest_eigenvalue);
  CHECK(a.eigenvalues == b.eigenvalues);  // deterministic: a fixed start vector
}
