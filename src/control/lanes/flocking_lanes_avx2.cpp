// The flocking sums in AVX2 lanes (four doubles, two registers a group of eight): this file alone is built with -mavx2.
#define SWARMBOX_LANES_ARCH xsimd::avx2
#define SWARMBOX_LANES_ENTRY flocking_row_sum_avx2
#include "control/lanes/flocking_lanes.inl"
