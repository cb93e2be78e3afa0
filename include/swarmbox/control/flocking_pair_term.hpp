#pragma once
// The flocking law's pair term, written once for any number type: double where rows are summed
// one by one, a batch of vector lanes (xsimd) where eight robots' rows are summed at once, one
// robot per lane. Each step is one IEEE operation in a fixed order (the lanes' files are built
// without fused multiply-adds), so both give the same bits.
#include <cmath>

namespace swarmbox {

/// Alignment and cohesion along one axis, from robot i's view of neighbour j:
/// α (v_j − v_i) + β (p_j − p_i), with dv = v_j − v_i and d = p_j − p_i.
template <class T>
T flocking_attraction(double alpha, double beta, T dv, T d) {
  return T(alpha) * dv + T(beta) * d;
}

/// −1/‖d‖^E from d² = ‖d‖², ‖d‖^E multiplied out as power_of does: the power separation's scale.
template <int E, class T>
T whole_power_scale(T d2) {
  using std::sqrt;
  const T r = sqrt(d2);
  T p = r;
  if constexpr (E == 2) p = r * r;
  if constexpr (E == 3) p = r * r * r;
  if constexpr (E == 4) p = (r * r) * (r * r);
  return T(-1.0) / p;
}

/// s(d) = d / ‖d‖^E (the power separation for whole E = n + 2) with d = p_i − p_j: −(q d),
/// q = −1/‖d‖^E. (Negation is exact, so −(q d) = q (p_j − p_i) to the bit: the lanes take that form
/// from the d² they already hold.)
template <int E, class T>
void whole_power_separation(T dx, T dy, T& sx, T& sy) {
  const T q = whole_power_scale<E>(dx * dx + dy * dy);
  sx = -(q * dx);
  sy = -(q * dy);
}

}  // namespace swarmbox
