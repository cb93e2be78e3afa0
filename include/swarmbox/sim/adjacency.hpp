#pragma once
// A network as a matrix, for the graph analyses (analysis/spectral.hpp): apart from network.hpp so
// that a file asking only for neighbours does not parse Eigen.
#include <Eigen/Core>  // the matrix types only: the solvers are spectral.cpp's

#include "swarmbox/state.hpp"
#include "swarmbox/world.hpp"

namespace swarmbox {

/// The N×N adjacency of a network spec at a state (a_ij: i hears j).
Eigen::MatrixXd adjacency_matrix(const NetworkSpec& spec, const State& state);

}  // namespace swarmbox
