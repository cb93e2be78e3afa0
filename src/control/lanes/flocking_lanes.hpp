#pragma once
// One flocking row sum per vector unit, each defined in its own file built for that unit:
// nullptr where the law's exponent is not covered.
#include "swarmbox/control/flocking_lanes.hpp"

namespace swarmbox {

FlockingRowSum flocking_row_sum_avx512(const FlockingLaneLaw& law);
FlockingRowSum flocking_row_sum_avx2(const FlockingLaneLaw& law);

}  // namespace swarmbox
