// Simulation::pairs / PairSearch: every pair closer than ρ, once, i < j, with exact distances.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "swarmbox/sim/network.hpp"
#include "swarmbox/sim/pairs.hpp"
#include "swarmbox/simulation.hpp"
#include "swarmbox/world_files/world_loader.hpp"

using namespace swarmbox;

namespace {

std::vector<std::pair<std::uint32_t, std::uint32_t>> sorted_pairs(const NeighborPairs& p) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> v;
  for (std::size_t k = 0; k < p.size(); ++k)
    v.emplace_back(static_cast<std::uint32_t>(p.i[k]), static_cast<std::uint32_t>(p.j[k]));
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST_CASE("the pair search finds each pair closer than rho once, i < j, with its exact distance") {
  std::mt19937_64 rng(5);
  PairSearch search;
  NeighborPairs found;
  // 1,000 points search in one part, 10,000 on the workers; a crowd (many per cell) and a sparse spread
  struct Spread {
    std::size_t n;
    double side;
  };
  for (const Spread spread : {Spread{1000, 30.0}, Spread{10000, 100.0}, Spread{10000, 10.0}}) {
    const std::size_t n = spread.n;
    const double side = spread.side;
    for (double rho : {0.5, 2.0}) {
      CAPTURE(n);
      CAPTURE(side);
      CAPTURE(rho);
      std::uniform_real_distribution<double> u(0.0, side);
      std::vector<double> x(n), y(n);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = u(rng), y[i] = u(rng);
      search.find(x, y, rho, found, true);
      REQUIRE(found.distance.size() == found.size());
      bool ordered = true, exact = true, within = true;
      for (std::size_t k = 0; k < found.size(); ++k) {
        const auto i = static_cast<std::size_t>(found.i[k]), j = static_cast<std::size_t>(found.j[k]);
        ordered = ordered && i < j;
        const double dx = x[j] - x[i], dy = y[j] - y[i];
        exact = exact && found.distance[k] == std::sqrt(dx * dx + dy * dy);  // bit for bit what numpy computes
        within = within && found.distance[k] < rho;
      }
      CHECK(ordered);
      CHECK(exact);
      CHECK(within);
      CHECK(sorted_pairs(found) == pairs_within(x, y, rho));  // pairs_within is checked against all pairs
      // the buffers are reused: a second search without distances leaves none
      search.find(x, y, rho, found, false);
      CHECK(found.distance.empty());
      CHECK(sorted_pairs(found) == pairs_within(x, y, rho));
    }
  }
}

TEST_CASE("Simulation::pairs searches the current state") {
  Simulation sim(world_from_yaml(R"(name: pairs
time: {dt: 0.1, duration: 1}
physics: euler
robots:
  - {model: single_integrator, radius: 0, position: [[0, 0], [0.9, 0], [2.5, 0], [2.5, 0.95], [9, 9]]}
network: {type: complete}
controller: {type: consensus}
)",
                                 "pairs.yaml"));
  NeighborPairs p;
  sim.pairs(1.0, p, true);
  CHECK(sorted_pairs(p) == std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 1}, {2, 3}});
  CHECK_THROWS_AS(sim.pairs(0.0, p), std::invalid_argument);
  while (!sim.done()) sim.step();  // all-to-all consensus: everyone ends near the centroid
  sim.pairs(1.0, p);
  CHECK(p.size() == 10);
}
