#pragma once
// Rounding tidied out of a computed Laplacian spectrum, shared by the dense and the sparse analyses.
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace swarmbox::detail {

/// Exact zeros and real values where the solver's rounding hides them, then sorted by real part,
/// then imaginary part. A defective (repeated) eigenvalue comes out of a solver with an error near
/// ε^(1/m), about 1e-8 for m = 2 or 3: imaginary parts that small are rounding.
/// `round_zeros` false: the zeros are exact already (one per connected component, set so) and
/// every other value is a connected component's, positive however small (λ₂ of a path of 100,000
/// robots is 1e-9): only sorted.
inline void tidy_spectrum(std::vector<std::complex<double>>& eigenvalues, bool round_zeros = true) {
  double largest = 1.0;
  for (const auto& l : eigenvalues) largest = std::max(largest, std::abs(l));
  const double zero = round_zeros ? 1e-9 * largest : 0.0;  // this close to zero, relative to the largest, is zero
  for (auto& l : eigenvalues) {
    if (std::abs(l.real()) < zero) l.real(0.0);
    if (std::abs(l.imag()) < 1e3 * zero) l.imag(0.0);
  }
  std::sort(eigenvalues.begin(), eigenvalues.end(),
            [](auto x, auto y) { return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag(); });
}

}  // namespace swarmbox::detail
