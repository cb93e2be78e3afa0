// The body of flocking_lanes_avx512.cpp and flocking_lanes_avx2.cpp: included once in each, with
// SWARMBOX_LANES_ARCH (an xsimd architecture) and SWARMBOX_LANES_ENTRY (the function's name) set.
// Everything but the entry has internal linkage, so nothing built here for the wider unit can stand
// in for code the rest of the library runs on any x86-64.
#include <algorithm>
#include <cmath>

#include <xsimd/xsimd.hpp>

#include "control/lanes/flocking_lanes.hpp"
#include "swarmbox/control/flocking_pair_term.hpp"

namespace swarmbox {
namespace {

using Lanes = xsimd::batch<double, SWARMBOX_LANES_ARCH>;
constexpr std::uint32_t kWidth = static_cast<std::uint32_t>(Lanes::size);
constexpr std::uint32_t kRegisters = kLaneGroup / kWidth;  // registers a group of eight candidates
static_assert(kLaneGroup % kWidth == 0, "a group is a whole number of vector registers");
static_assert(kWidth <= StencilRow::kSpare, "a register's forward writes fit the spare entries");

// The two places this file reaches below xsimd (8.1 has no compress): a mask as bits, and the
// slots of a mask's lanes packed to the front.

// The lanes of a mask as bits, lane l at bit l (an AVX-512 mask is those bits already; AVX2 keeps a
// mask as doubles of all ones)
template <class Mask>
unsigned lane_bits(const Mask& m) {
  if constexpr (kWidth == 4)
    return static_cast<unsigned>(_mm256_movemask_pd(m));
  else
    return static_cast<unsigned>(static_cast<typename Mask::register_type>(m));
}

// For each mask of kWidth ≤ 8 lanes, its set lanes in ascending order, then zeros
struct Compress {
  std::uint8_t lanes[256][8] = {};
  constexpr Compress() {
    for (unsigned m = 0; m < 256; ++m)
      for (unsigned l = 0, k = 0; l < 8; ++l)
        if (m >> l & 1U) lanes[m][k++] = static_cast<std::uint8_t>(l);
  }
};
constexpr Compress kCompress;

// Writes base + l for each set lane l of `bits`, ascending, to out[0 ..), and kWidth entries in all
// (those past the set lanes are scratch): one compress in a register and one store with AVX-512
// (its compress straight to memory is slow on Zen 4), one entry at a time from the table otherwise
void write_lanes(std::uint32_t* out, std::uint32_t base, unsigned bits) {
  if constexpr (kWidth == 8) {
    const __m512i slots = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(base)),
                                           _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 0, 0, 0, 0, 0, 0, 0, 0));
    const __m512i packed = _mm512_maskz_compress_epi32(static_cast<__mmask16>(bits), slots);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm512_castsi512_si256(packed));
  } else {
    const std::uint8_t* set = kCompress.lanes[bits];
    for (std::uint32_t l = 0; l < kWidth; ++l) out[l] = base + set[l];
  }
}

// Lane l of register h adds, for each of its candidates in turn that is a neighbour,
// α dv + β d and then γ s(−d) (w = 1 on a radius network); the others keep their sum — as the
// one-at-a-time path skips them, and as adding +0.0 would (a sum started at +0.0 is never −0.0).
template <int E, bool Separate>
std::uint32_t row_sum(const FlockingLaneLaw& law, const SlotState& p, const StencilRow& row, double& out_x,
                      double& out_y, std::uint32_t* forward) {
  // the state's arrays and the gains in registers for the whole row (read through the references,
  // they were read again after every store to forward)
  const double *const x = p.x, *const y = p.y, *const vx = p.vx, *const vy = p.vy;
  const double alpha = law.alpha, beta = law.beta;
  const std::uint32_t a = row.slot;
  const Lanes mx(x[a]), my(y[a]), mvx(vx[a]), mvy(vy[a]);
  const Lanes me(static_cast<double>(a)), rho2(p.rho2), zero(0.0), one(1.0), gamma(law.gamma), far(INFINITY);
  alignas(64) double iota[kWidth];
  for (std::uint32_t l = 0; l < kWidth; ++l) iota[l] = l;
  const Lanes lane = Lanes::load_aligned(iota);
  std::uint32_t found = 0;
  Lanes ax[kRegisters], ay[kRegisters], nearest = far;  // the least d² of a neighbour above, by lane
  for (std::uint32_t h = 0; h < kRegisters; ++h) ax[h] = zero, ay[h] = zero;
  for (int r = 0; r < row.count; ++r) {
    const auto [first, last] = row.ranges[r];
    const Lanes end(static_cast<double>(last)), width(static_cast<double>(kWidth));
    Lanes slot = Lanes(static_cast<double>(first)) + lane;  // each lane's slot, whole numbers: exact
    for (std::uint32_t group = first; group < last; group += kLaneGroup)
      for (std::uint32_t h = 0; h < kRegisters; ++h, slot = slot + width) {
        const std::uint32_t base = group + h * kWidth;
        const Lanes dx = Lanes::load_unaligned(x + base) - mx, dy = Lanes::load_unaligned(y + base) - my;
        const Lanes d2 = dx * dx + dy * dy;
        const auto in = (slot < end) & (slot != me) & (d2 < rho2);
        const Lanes dvx = Lanes::load_unaligned(vx + base) - mvx, dvy = Lanes::load_unaligned(vy + base) - mvy;
        ax[h] = xsimd::select(in, ax[h] + flocking_attraction(alpha, beta, dvx, dx), ax[h]);
        ay[h] = xsimd::select(in, ay[h] + flocking_attraction(alpha, beta, dvy, dy), ay[h]);
        if constexpr (Separate) {
          // s(p_i − p_j) = q (p_j − p_i), the same bits as whole_power_separation's −(q (p_i − p_j));
          // a lane that is out sees d² = 1, not 0/0
          const Lanes q = whole_power_scale<E>(xsimd::select(in, d2, one));
          ax[h] = xsimd::select(in, ax[h] + gamma * (q * dx), ax[h]);
          ay[h] = xsimd::select(in, ay[h] + gamma * (q * dy), ay[h]);
        }
        // the neighbours above, packed to the front of kWidth entries written without a branch
        const auto above = in & (slot > me);
        nearest = xsimd::min(nearest, xsimd::select(above, d2, far));
        const unsigned up = lane_bits(above);
        write_lanes(forward + found, base, up);
        found += static_cast<std::uint32_t>(__builtin_popcount(up));
      }
  }
  alignas(64) double sx[kLaneGroup], sy[kLaneGroup];
  for (std::uint32_t h = 0; h < kRegisters; ++h) ax[h].store_aligned(sx + h * kWidth), ay[h].store_aligned(sy + h * kWidth);
  out_x = lane_total(sx);
  out_y = lane_total(sy);
  alignas(64) double near[kWidth];
  nearest.store_aligned(near);
  row.nearest_d2 = *std::min_element(near, near + kWidth);
  return found;
}

template <int E>
FlockingRowSum for_exponent(bool separate) {
  return separate ? &row_sum<E, true> : &row_sum<E, false>;
}

}  // namespace

FlockingRowSum SWARMBOX_LANES_ENTRY(const FlockingLaneLaw& law) {
  const bool separate = law.gamma != 0.0;
  switch (law.exponent) {
    case 1: return for_exponent<1>(separate);
    case 2: return for_exponent<2>(separate);
    case 3: return for_exponent<3>(separate);
    case 4: return for_exponent<4>(separate);
    default: return nullptr;
  }
}

}  // namespace swarmbox
