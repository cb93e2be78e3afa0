#pragma once
// What a grid point's seeds say together: mean, sample standard deviation, extremes and a 95%
// interval — Student's t for a mean, Wilson's score interval for a proportion (0/1 outcomes, where
// the t interval collapses to a point when every seed agrees).
#include <cstddef>
#include <vector>

namespace swarmbox {

struct Spread {
  std::size_t n = 0;
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;  ///< std: with n − 1 (NaN when n < 2)
  double low = 0.0, high = 0.0;                        ///< the 95% interval (NaN when n < 2 for a mean)
};

/// The quantile of Student's t distribution with `dof` degrees of freedom (p in (0, 1)).
double student_t_quantile(double p, double dof);

/// n, mean, std, min, max and mean ± t(0.975, n−1)·std/√n. Empty: n = 0, the rest NaN.
Spread spread_of(const std::vector<double>& values);

/// The same for 0/1 values, with the interval Wilson's (defined from n = 1).
Spread proportion_spread(const std::vector<double>& zero_ones);

}  // namespace swarmbox
