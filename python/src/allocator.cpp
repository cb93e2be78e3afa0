// numpy's temporaries on the heap. A numpy law over 10,000 robots makes dozens of arrays of a few
// hundred KB per step. glibc's default gives the top of its heap back to the system whenever more
// than twice the largest freed block lies free there, and every one of those pages is faulted in
// again by the next step's arrays: on this project's 2-core VM that was 4.3 of a 5.0 ms numpy law
// (bench/bench_python.py). Pinned at import to the ceiling glibc's own adaptive thresholds reach
// (mmap above 32 MiB, trim above 64 MiB free), the law keeps its pages; a process holds at most
// 64 MiB of freed memory more. SWARMBOX_TUNE_MALLOC=0, or any MALLOC_* / glibc.malloc tunable the
// user set, leaves glibc as it is.
#include <cstdlib>
#include <cstring>

#include "bindings.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace swarmbox::python {
namespace {

constexpr int kMmapThreshold = 32 << 20;  // DEFAULT_MMAP_THRESHOLD_MAX on 64-bit glibc
constexpr int kTrimThreshold = 2 * kMmapThreshold;  // glibc's own rule: trim at twice the mmap threshold

bool user_set_malloc() {
  for (const char* name : {"MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_", "MALLOC_TOP_PAD_", "MALLOC_MMAP_MAX_"})
    if (std::getenv(name)) return true;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  return tunables && std::strstr(tunables, "glibc.malloc.");
}

bool tune_malloc() {
#if defined(__GLIBC__)
  const char* wanted = std::getenv("SWARMBOX_TUNE_MALLOC");
  if ((wanted && std::strcmp(wanted, "0") == 0) || user_set_malloc()) return false;
  return mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1 && mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
#else
  return false;
#endif
}

}  // namespace

void bind_allocator(pybind11::module_& m) {
  static const bool tuned = tune_malloc();  // once per process, whatever imports the module again
  m.attr("_malloc_tuned") = tuned;
}

}  // namespace swarmbox::python
