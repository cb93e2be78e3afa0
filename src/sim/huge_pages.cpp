#include "swarmbox/sim/huge_pages.hpp"

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace swarmbox {
namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;

}  // namespace

void* allocate_huge_pages(std::size_t bytes) {
  if (bytes < kHuge) return ::operator new(bytes);
  const std::size_t whole = (bytes + kHuge - 1) / kHuge * kHuge;
  void* p = std::aligned_alloc(kHuge, whole);
  if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  ::madvise(p, whole, MADV_HUGEPAGE);  // advice: ignored where huge pages are off
#endif
  return p;
}

void free_huge_pages(void* p, std::size_t bytes) noexcept {
  if (bytes < kHuge)
    ::operator delete(p);
  else
    std::free(p);
}

}  // namespace swarmbox
