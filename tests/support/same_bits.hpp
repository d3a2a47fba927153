// Bitwise equality of doubles (tests of results that must not change by one ulp).
#pragma once

#include <cstring>
#include <vector>

namespace shockfrac::test {

inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

} // namespace shockfrac::test
