#include "swarmbox/sim/huge_pages.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace swarmbox {
namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;

// whether madvise(MADV_HUGEPAGE) gets huge pages here ("[always]" or "[madvise]"): else a scratch
// array rounded up to whole 2 MiB and populated would back 4 KiB pages it never uses
bool transparent_huge_pages() {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  static const bool on = [] {
    std::FILE* f = std::fopen("/sys/kernel/mm/transparent_hugepage/enabled", "r");
    if (!f) return false;
    char line[128] = {};
    const bool read = std::fgets(line, sizeof line, f) != nullptr;
    std::fclose(f);
    return read && std::strstr(line, "[never]") == nullptr;
  }();
  return on;
#else
  return false;
#endif
}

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

void populate_pages(void* p, std::size_t bytes) noexcept {
#if defined(__linux__)
  constexpr int kPopulateWrite = 23;  // MADV_POPULATE_WRITE (Linux 5.14), absent from older headers
  constexpr std::uintptr_t kPage = 4096;
  const auto first = reinterpret_cast<std::uintptr_t>(p) & ~(kPage - 1);
  const auto last = reinterpret_cast<std::uintptr_t>(p) + bytes;
  if (bytes > 0) ::madvise(reinterpret_cast<void*>(first), last - first, kPopulateWrite);  // EINVAL where unknown
#else
  (void)p, (void)bytes;
#endif
}

void* allocate_scratch(std::size_t bytes) {
  if (bytes < kHuge || !transparent_huge_pages()) {
    void* p = std::malloc(bytes > 0 ? bytes : 1);
    if (!p) throw std::bad_alloc();
    // below a huge page, its own 4 KiB pages backed in one call: rounded up to a whole huge page,
    // a 400 KB array zeroed five times its size, and fresh huge pages were at times ten times
    // slower to back than small ones (a virtual machine's host backing them anew)
    if (bytes >= kScratchPopulateFrom) populate_pages(p, bytes);
    return p;
  }
  // whole huge pages, as allocate_huge_pages gives them from 2 MiB (freed by std::free too)
  const std::size_t whole = (bytes + kHuge - 1) / kHuge * kHuge;
  void* p = allocate_huge_pages(whole);
  populate_pages(p, whole);
  return p;
}

void free_huge_pages(void* p, std::size_t bytes) noexcept {
  if (bytes < kHuge)
    ::operator delete(p);
  else
    std::free(p);
}

}  // namespace swarmbox
