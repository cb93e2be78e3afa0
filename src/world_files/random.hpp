#pragma once
// Seeded random numbers that are the same on every platform: mt19937_64 is fully specified by the
// standard, but std::normal_distribution is not, so the distributions are written out here.
#include <cstdint>
#include <random>

namespace swarmbox {

class Random {
 public:
  /// One independent stream per (seed, stream): changing one group's draws never shifts another's.
  Random(std::uint64_t seed, std::uint64_t stream);
  double uniform01();                      ///< [0, 1)
  double uniform(double lo, double hi);    ///< [lo, hi)
  double normal(double mean, double std);  ///< Box–Muller

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace swarmbox
