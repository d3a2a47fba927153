// Structure-of-arrays storage of five cell fields (conserved rho, mx, my, mz, E or primitive
// rho, u, v, w, p) over a grid's storage cells (interior and ghosts), x fastest.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstring>
#include <new>
#include <sys/mman.h>
#include <vector>

namespace shockfrac::fluid {

/// Allocator that starts each array at a different offset modulo 4 KiB (a rotating multiple of
/// 64 bytes). Large arrays otherwise all start at the same page offset, and the dozen or more
/// same-index streams of a finite-volume kernel compete for the same few L1 cache sets.
/// Arrays of 4 MiB and more are asked to live on transparent huge pages (madvise): a 3D sweep
/// touches a few pages per stream and z-plane, and on 4 KiB pages that costs TLB misses.
template <class T>
struct StaggeredAllocator {
  using value_type = T;
  StaggeredAllocator() = default;
  template <class U>
  StaggeredAllocator(const StaggeredAllocator<U>&) {}

  T* allocate(std::size_t n) {
    static std::atomic<unsigned> next{0};
    const std::size_t shift = 64 * (1 + next++ % 63);
    const std::size_t bytes = n * sizeof(T) + shift;
    char* raw = static_cast<char*>(::operator new(bytes, alignment(n)));
    if (huge(n)) madvise(raw, (bytes + huge_page - 1) / huge_page * huge_page, MADV_HUGEPAGE);
    std::memcpy(raw + shift - sizeof shift, &shift, sizeof shift);
    return reinterpret_cast<T*>(raw + shift);
  }
  void deallocate(T* p, std::size_t n) {
    char* c = reinterpret_cast<char*>(p);
    std::size_t shift = 0;
    std::memcpy(&shift, c - sizeof shift, sizeof shift);
    ::operator delete(c - shift, alignment(n));
  }
  template <class U>
  bool operator==(const StaggeredAllocator<U>&) const {
    return true;
  }

private:
  static constexpr std::size_t huge_page = std::size_t(2) << 20;
  static bool huge(std::size_t n) { return n * sizeof(T) >= 2 * huge_page; }
  static std::align_val_t alignment(std::size_t n) {
    return std::align_val_t{huge(n) ? huge_page : 64};
  }
};

/// One cell field (or a per-cell flag) with a staggered start (see StaggeredAllocator).
using CellArray = std::vector<double, StaggeredAllocator<double>>;
using Fields = std::array<CellArray, 5>;

inline Fields make_fields(std::size_t cells, double value = 0.0) {
  Fields f;
  for (auto& v : f) v.assign(cells, value);
  return f;
}

} // namespace shockfrac::fluid
