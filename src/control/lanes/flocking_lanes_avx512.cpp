// The flocking sums in AVX-512 lanes (eight doubles): this file alone is built with -mavx512f.
#define SWARMBOX_LANES_ARCH xsimd::avx512f
#define SWARMBOX_LANES_ENTRY flocking_row_sum_avx512
#include "control/lanes/flocking_lanes.inl"
