// Minimal SIMD layer for the face kernels: a GCC vector type of 8 (AVX-512), 4 (AVX) or 2 (SSE2)
// doubles and the few operations the generic kernels need, with scalar overloads so that the same
// templates serve both. (GCC keeps an errno branch around std::sqrt, which blocks
// auto-vectorization.)
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <immintrin.h>

namespace shockfrac::fluid::simd {

#if defined(__AVX512F__)
inline constexpr int lanes = 8;
using vd = double __attribute__((vector_size(64)));
using vmask = decltype(vd{} < vd{});
inline vd sqrt_(vd x) {
  return __builtin_ia32_sqrtpd512_mask(x, x, char(-1), 4); // all lanes, current rounding mode
}
#elif defined(__AVX__)
inline constexpr int lanes = 4;
using vd = double __attribute__((vector_size(32)));
using vmask = decltype(vd{} < vd{});
inline vd sqrt_(vd x) {
  return __builtin_ia32_sqrtpd256(x);
}
#else
inline constexpr int lanes = 2;
using vd = double __attribute__((vector_size(16)));
using vmask = decltype(vd{} < vd{});
inline vd sqrt_(vd x) {
  return __builtin_ia32_sqrtpd(x);
}
#endif

// sqrt(a / rho) for a, rho > 0, as a / sqrt(a rho): with AVX-512 from the 14-bit reciprocal
// square root and two Newton steps (relative error about 1e-16, no divide or square-root unit);
// otherwise exactly.
inline vd sqrt_ratio_(vd a, vd rho) {
#if defined(__AVX512F__)
  const vd x = a * rho;
#pragma GCC diagnostic push // GCC 12's intrinsic passes an undefined source for the masked lanes
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
  vd y = vd(_mm512_rsqrt14_pd(__m512d(x)));
#pragma GCC diagnostic pop
  y = y * (1.5 - 0.5 * x * y * y);
  y = y * (1.5 - 0.5 * x * y * y);
  return a * y;
#else
  return sqrt_(a / rho);
#endif
}

inline vd load(const double* p) {
  vd v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, vd v) {
  std::memcpy(p, &v, sizeof v);
}
inline vd splat(double x) {
  return vd{} + x;
}
inline vd min_(vd a, vd b) {
  return a < b ? a : b;
}
inline vd max_(vd a, vd b) {
  return a > b ? a : b;
}
inline vd abs_(vd a) {
  return a < 0.0 ? -a : a;
}
inline vd select_(vmask m, vd a, vd b) {
  return m ? a : b;
}
inline vmask and_(vmask a, vmask b) {
  return a & b;
}
// Bit i set where lane i of m is set.
inline unsigned bits_(vmask m) {
#if defined(__AVX512F__)
  return _mm512_test_epi64_mask(__m512i(m), __m512i(m));
#elif defined(__AVX__)
  return unsigned(_mm256_movemask_pd(__m256d(m)));
#else
  return unsigned(_mm_movemask_pd(__m128d(m)));
#endif
}
inline bool all_(vmask m) {
  return bits_(m) == (1u << lanes) - 1;
}
inline vmask not_(vmask m) {
  return ~m;
}
inline int count_(vmask m) { // lanes set
  return __builtin_popcount(bits_(m));
}

inline double sqrt_(double x) {
  return std::sqrt(x);
}
inline double sqrt_ratio_(double a, double rho) {
  return std::sqrt(a / rho);
}
inline double min_(double a, double b) {
  return std::min(a, b);
}
inline double max_(double a, double b) {
  return std::max(a, b);
}
inline double abs_(double a) {
  return std::abs(a);
}
inline double select_(bool m, double a, double b) {
  return m ? a : b;
}
inline bool and_(bool a, bool b) {
  return a && b;
}
inline bool all_(bool m) {
  return m;
}
inline bool not_(bool m) {
  return !m;
}
inline int count_(bool m) {
  return m ? 1 : 0;
}

} // namespace shockfrac::fluid::simd
