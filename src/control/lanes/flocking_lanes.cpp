#include "control/lanes/flocking_lanes.hpp"

#include <cstdlib>
#include <cstring>

namespace swarmbox {

FlockingRowSum flocking_row_sum(const FlockingLaneLaw& law) {
  // SWARMBOX_LANES=off: one candidate at a time (the same bits; what the tests compare the lanes with)
  const char* asked = std::getenv("SWARMBOX_LANES");
  const bool off = asked && std::strcmp(asked, "off") == 0;
  if (off) return nullptr;
#if defined(SWARMBOX_HAVE_LANES)
  const bool avx2_only = asked && std::strcmp(asked, "avx2") == 0;
  if (!avx2_only && __builtin_cpu_supports("avx512f")) return flocking_row_sum_avx512(law);
  if (__builtin_cpu_supports("avx2")) return flocking_row_sum_avx2(law);
#endif
  (void)law;
  return nullptr;
}

}  // namespace swarmbox
