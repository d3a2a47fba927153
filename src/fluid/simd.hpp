// Minimal SIMD layer for the face kernels: a GCC vector type of 8 (AVX-512), 4 (AVX) or 2 (SSE2)
// doubles and the few operations the generic kernels need, with scalar overloads so that the same
// templates serve both. (GCC keeps an errno branch around std::sqrt, which blocks
// auto-vectorization.)
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>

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
inline bool all_(vmask m) {
  for (int i = 0; i < lanes; ++i)
    if (!m[i]) return false;
  return true;
}

inline double sqrt_(double x) {
  return std::sqrt(x);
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

} // namespace shockfrac::fluid::simd
