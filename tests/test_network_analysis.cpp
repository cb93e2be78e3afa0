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

TEST_CASE("a big complete graph's spectrum is 0 and N, in closed form, an explicit graph's edges are read") {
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

// Before (issue 50): path and cycle graphs of 1,500 robots and more, and a 2,000-robot line on a
// radius network, failed with "the sparse eigensolver did not converge" (check said ok, then run
// and graph exited 1); a named graph of 10,000 robots held an N×N matrix (800 MB) and 100,000 ran
// out of memory.
TEST_CASE("the spectrum is found for path, cycle, star, complete and radius networks up to 100,000 robots") {
  const double pi = std::acos(-1.0);
  auto world_of = [](std::size_t n, const std::string& network, const std::string& position) {
    return world_from_yaml("name: big\ntime: {dt: 0.01, duration: 0.01}\nphysics: euler\nrobots:\n"
                           "  - {model: single_integrator, radius: 0, count: " + std::to_string(n) +
                               ", position: " + position + "}\nnetwork: " + network + "\ncontroller: {type: consensus}\n",
                           "big.yaml");
  };
  const std::string uniform = "{uniform: {min: [0, 0], max: [100, 100]}}";
  for (const std::size_t n : {1500, 10000, 100000}) {
    CAPTURE(n);
    const double N = static_cast<double>(n);
    struct Case {
      std::string network;
      double lambda2, largest;
    };
    // closed forms: a path's λ_k = 2 − 2 cos(kπ/N), a cycle's 2 − 2 cos(2kπ/N), a star's 1 and N,
    // K_N's N
    const std::vector<Case> cases{
        {"{type: graph, named: path}", 2.0 - 2.0 * std::cos(pi / N), 2.0 + 2.0 * std::cos(pi / N)},
        {"{type: graph, named: cycle}", 2.0 - 2.0 * std::cos(2.0 * pi / N), n % 2 ? 2.0 + 2.0 * std::cos(pi / N) : 4.0},
        {"{type: graph, named: star}", 1.0, N},
        {"{type: complete}", N, N}};
    for (const Case& c : cases) {
      CAPTURE(c.network);
      const World w = world_of(n, c.network, uniform);
      const GraphAnalysis g = analyze_network(*w.network, initial_state(w));
      CHECK(g.components.size() == 1);
      CHECK(g.algebraic_connectivity == doctest::Approx(c.lambda2).epsilon(1e-6));
      CHECK(g.largest_eigenvalue == doctest::Approx(c.largest).epsilon(1e-9));
      if (n > kDenseAdjacencyLimit) CHECK(w.network->adjacency.empty());  // the rows only
    }
    // a line of robots 1 m apart on a radius network of 1.5 m is the path
    std::string points = "[";
    for (std::size_t i = 0; i < n; ++i) points += (i ? ", [" : "[") + std::to_string(i) + ", 0]";
    const World line = world_of(n, "{type: radius, rho: 1.5}", points + "]");
    const GraphAnalysis g = analyze_network(*line.network, initial_state(line));
    REQUIRE(g.components.size() == 1);
    CHECK(g.algebraic_connectivity == doctest::Approx(2.0 - 2.0 * std::cos(pi / N)).epsilon(1e-6));
    // a uniform crowd in pieces: every piece's spectrum, its zero exact (100,000 such robots take
    // eight seconds, the sparse Cholesky of a 2-D mesh: BENCHMARKS.md, not a test's time)
    if (n > 10000) continue;
    const World crowd = world_of(n, "{type: radius, rho: 1.0}", uniform);
    const GraphAnalysis pieces = analyze_network(*crowd.network, initial_state(crowd));
    CHECK(pieces.eigenvalues.size() >= pieces.components.size());
    CHECK(pieces.algebraic_connectivity == (pieces.components.size() > 1 ? 0.0 : pieces.algebraic_connectivity));
  }
}
