#pragma once
// Big buffers written once, first page to last (the figures' series): each is allocated on 2 MiB
// boundaries with transparent huge pages asked for, so that its first touch costs one page fault
// per 2 MiB rather than 512. On a virtual machine a 4 KiB fault took 9 µs here, which made
// recording a 10,000-robot flock's series cost as much as its law; only the 2 MiB blocks wholly
// inside a buffer of the allocator's C library can be advised, hence the alignment.
#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

namespace swarmbox {

/// At least `bytes` bytes; 2 MiB-aligned and advised for huge pages from 2 MiB up. Throws
/// std::bad_alloc.
void* allocate_huge_pages(std::size_t bytes);
/// Backs [p, p + bytes) with memory now, in one call rather than a page fault per page: on a
/// virtual machine a huge page populated so cost a fifth of one faulted in by its first write.
/// Advice only: does nothing where the system cannot (no MADV_POPULATE_WRITE before Linux 5.14).
void populate_pages(void* p, std::size_t bytes) noexcept;
/// Frees what allocate_huge_pages(bytes) returned.
void free_huge_pages(void* p, std::size_t bytes) noexcept;

/// At least `bytes` bytes for a working array a run allocates once and then reuses every step
/// (a grid's sorted copy, the law's sums), backed at once (populate_pages) from
/// kScratchPopulateFrom up: from 2 MiB up and where the system has transparent huge pages, in
/// whole huge pages. Faulted in 4 KiB at a time, a 100,000-robot flock's first steps took three
/// times a later one's on a virtual machine. Throws std::bad_alloc; freed with std::free.
void* allocate_scratch(std::size_t bytes);
inline constexpr std::size_t kScratchPopulateFrom = std::size_t{256} << 10;

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_huge_pages(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { free_huge_pages(p, n * sizeof(T)); }
  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }
};

/// HugePageAllocator whose vectors grow without filling: resize(n) leaves new numbers unset, for
/// buffers that are written right after they grow (the figures' series: filled with zeros first,
/// every sample was written twice).
template <class T>
struct HugePageAllocatorNoFill : HugePageAllocator<T> {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = HugePageAllocatorNoFill<U>;
  };
  HugePageAllocatorNoFill() = default;
  template <class U>
  HugePageAllocatorNoFill(const HugePageAllocatorNoFill<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialised: a number is left as it is
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  friend bool operator==(const HugePageAllocatorNoFill&, const HugePageAllocatorNoFill&) { return true; }
};

/// Allocator of allocate_scratch's arrays.
template <class T>
struct ScratchAllocator {
  using value_type = T;
  ScratchAllocator() = default;
  template <class U>
  ScratchAllocator(const ScratchAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_scratch(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }
  friend bool operator==(const ScratchAllocator&, const ScratchAllocator&) { return true; }
};

/// A working array of allocate_scratch's memory.
template <class T>
using ScratchVector = std::vector<T, ScratchAllocator<T>>;

}  // namespace swarmbox
