// Statistical specimens (physics.md 6.5): a per-element Tuler-Butcher threshold sigma_star drawn
// from a Weibull distribution, spatially correlated over a length, reproducible from a seed and
// independent of the thread count and the element order.
#pragma once

#include "solid/elements.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace shockfrac::solid {

enum class StrengthDistribution { uniform, weibull };

/// How sigma_star scatters from element to element; its median is DamageOptions::sigma_star.
struct StrengthScatter {
  StrengthDistribution distribution = StrengthDistribution::uniform;
  double modulus = 10.0;           // Weibull modulus m (> 0)
  double correlation_length = 0.0; // m; 0: independent per element
  std::uint64_t seed = 1;
  bool scattered() const { return distribution == StrengthDistribution::weibull; }
};

/// The Weibull quantile of probability u in (0, 1) with the given median and modulus:
/// lambda (-ln(1 - u))^(1/m), lambda = median / (ln 2)^(1/m).
double weibull_quantile(double median, double modulus, double u);

/// A standard normal number that depends only on (seed, key): counter-based, no sequence.
double hashed_normal(std::uint64_t seed, std::uint64_t key);

/// A correlated standard-normal field (dims = 2: over the (x, r) meridian plane of an
/// axisymmetric body; 3: over space): independent N(0, 1) values on a lattice of spacing lc / 2,
/// hashed from the seed and the global lattice index, averaged with the kernel
/// exp(-2 |x - x_i|^2 / lc^2) (to 1.5 lc) and divided by the root of the summed squared weights.
/// It is exactly N(0, 1) at every point, with correlation exp(-r^2 / lc^2) between points r
/// apart (lattice error ~1e-4), and does not depend on the box it is built for.
class CorrelatedNormalField {
public:
  /// Caches the lattice values over the box [lo, hi] (plus the kernel's reach).
  CorrelatedNormalField(int dims, double lc, std::uint64_t seed, const Vec3& lo, const Vec3& hi);
  double at(const Vec3& x) const; // x inside the box

private:
  int dims_;
  double a_, inv_lc2_, reach_;
  std::int64_t origin_[3]{}, extent_[3]{1, 1, 1};
  std::vector<double> values_; // lattice normals, x fastest
};

/// Per-element sigma_star (Pa) at the element centroids: Weibull(median, m) through the normal
/// CDF of the correlated field (lc > 0) or of an independent draw per element (lc = 0).
std::vector<double> element_strengths(std::span<const Vec3> centroids, int dims, double median,
                                      const StrengthScatter& scatter);

} // namespace shockfrac::solid
