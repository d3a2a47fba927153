// Structure-of-arrays storage of five cell fields (conserved rho, mx, my, mz, E or primitive
// rho, u, v, w, p) over a grid's storage cells (interior and ghosts), x fastest.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstring>
#include <new>
#include <vector>

namespace shockfrac::fluid {

/// Allocator that starts each array at a different offset modulo 4 KiB (a rotating multiple of
/// 64 bytes). Large arrays otherwise all start at the same page offset, and the dozen or more
/// same-index streams of a finite-volume kernel compete for the same few L1 cache sets.
template <class T>
struct StaggeredAllocator {
  using value_type = T;
  StaggeredAllocator() = default;
  template <class U>
  StaggeredAllocator(const StaggeredAllocator<U>&) {}

  T* allocate(std::size_t n) {
    static std::atomic<unsigned> next{0};
    const std::size_t shift = 64 * (1 + next++ % 63);
    char* raw = static_cast<char*>(::operator new(n * sizeof(T) + shift, align));
    std::memcpy(raw + shift - sizeof shift, &shift, sizeof shift);
    return reinterpret_cast<T*>(raw + shift);
  }
  void deallocate(T* p, std::size_t) {
    char* c = reinterpret_cast<char*>(p);
    std::size_t shift = 0;
    std::memcpy(&shift, c - sizeof shift, sizeof shift);
    ::operator delete(c - shift, align);
  }
  template <class U>
  bool operator==(const StaggeredAllocator<U>&) const {
    return true;
  }

private:
  static constexpr std::align_val_t align{64};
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
