#pragma once
// Artificial potentials for navigation: an attractive bowl at the goal plus one repulsive term per
// obstacle. Every function of p has its analytic gradient beside it (checked against finite
// differences in tests/test_potential.cpp).
#include <vector>

#include "swarmbox/vec2.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// d: from the nearest point of the obstacle's perimeter to p, d = (p − c)(1 − R/‖p − c‖).
/// For a point obstacle (R = 0) it is p − c. ‖d‖ is the distance from p to the perimeter.
Vec2 obstacle_offset(Vec2 p, const Obstacle& obstacle);

/// U_att(p) and ∇U_att(p).
double attractive_potential(const PotentialFieldSpec& spec, Vec2 p);
Vec2 attractive_gradient(const PotentialFieldSpec& spec, Vec2 p);

/// U_rep as a function of d, and its gradient with respect to p. Because U_rep depends on ‖d‖ only
/// and ∇_p ‖d‖ = d/‖d‖, the gradient is U_rep'(‖d‖) · d/‖d‖.
double repulsive_potential(const RepulsiveSpec& spec, double beta, Vec2 d);
Vec2 repulsive_gradient(const RepulsiveSpec& spec, double beta, Vec2 d);

/// The whole field: U = U_att + Σ_obstacles U_rep, and ∇U.
double potential(const PotentialFieldSpec& spec, const std::vector<Obstacle>& obstacles, Vec2 p);
Vec2 potential_gradient(const PotentialFieldSpec& spec, const std::vector<Obstacle>& obstacles, Vec2 p);

}  // namespace swarmbox
