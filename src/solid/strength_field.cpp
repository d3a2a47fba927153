// Weibull strength fields (physics.md 6.5): counter-based normal draws, a lattice-smoothed
// Gaussian field and the Gaussian-to-Weibull transform (a Gaussian copula: exact marginals).
#include "solid/strength_field.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <optional>

namespace shockfrac::solid {

namespace {

/// splitmix64's finaliser: a bijective 64-bit mix.
constexpr std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// A uniform number in (0, 1) from 53 bits of the hash.
double open_unit(std::uint64_t h) {
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

std::uint64_t lattice_key(std::int64_t i, std::int64_t j, std::int64_t k) {
  return mix(mix(mix(static_cast<std::uint64_t>(i)) ^ static_cast<std::uint64_t>(j)) ^
             static_cast<std::uint64_t>(k));
}

/// Independent draws are keyed by the centroid's bits, not the element's index, so that a
/// renumbered (or partitioned) mesh gets the same field.
std::uint64_t position_key(const Vec3& x) {
  return lattice_key(std::bit_cast<std::int64_t>(x[0]), std::bit_cast<std::int64_t>(x[1]),
                     std::bit_cast<std::int64_t>(x[2]));
}

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

} // namespace

double weibull_quantile(double median, double modulus, double u) {
  const double lambda = median / std::pow(std::numbers::ln2, 1.0 / modulus);
  return lambda * std::pow(-std::log1p(-u), 1.0 / modulus);
}

double hashed_normal(std::uint64_t seed, std::uint64_t key) { // Box-Muller on two hashes
  const std::uint64_t h = mix(mix(seed) ^ key);
  const double u1 = open_unit(h), u2 = open_unit(mix(h));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

CorrelatedNormalField::CorrelatedNormalField(int dims, double lc, std::uint64_t seed,
                                             const Vec3& lo, const Vec3& hi)
    : dims_(dims), a_(0.5 * lc), inv_lc2_(1.0 / (lc * lc)), reach_(1.5 * lc) {
  std::size_t count = 1;
  for (int d = 0; d < dims_; ++d) {
    origin_[d] = static_cast<std::int64_t>(std::floor((lo[d] - reach_) / a_));
    extent_[d] = static_cast<std::int64_t>(std::ceil((hi[d] + reach_) / a_)) - origin_[d] + 1;
    count *= static_cast<std::size_t>(extent_[d]);
  }
  values_.resize(count);
  const auto nx = extent_[0], ny = extent_[1];
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < extent_[2]; ++k)
    for (std::int64_t j = 0; j < ny; ++j)
      for (std::int64_t i = 0; i < nx; ++i)
        values_[(k * ny + j) * nx + i] = hashed_normal(
            seed, lattice_key(origin_[0] + i, origin_[1] + j, dims_ == 3 ? origin_[2] + k : 0));
}

double CorrelatedNormalField::at(const Vec3& x) const {
  std::int64_t lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int d = 0; d < dims_; ++d) {
    lo[d] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil((x[d] - reach_) / a_)) -
                                          origin_[d]);
    hi[d] = std::min<std::int64_t>(
        extent_[d] - 1, static_cast<std::int64_t>(std::floor((x[d] + reach_) / a_)) - origin_[d]);
  }
  double sum = 0.0, sum_w2 = 0.0;
  for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
        const double dx = (origin_[0] + i) * a_ - x[0], dy = (origin_[1] + j) * a_ - x[1];
        const double dz = dims_ == 3 ? (origin_[2] + k) * a_ - x[2] : 0.0;
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 > reach_ * reach_) continue;
        const double w = std::exp(-2.0 * r2 * inv_lc2_);
        sum += w * values_[(k * extent_[1] + j) * extent_[0] + i];
        sum_w2 += w * w;
      }
  return sum / std::sqrt(sum_w2);
}

std::vector<double> element_strengths(std::span<const Vec3> centroids, int dims, double median,
                                      const StrengthScatter& scatter) {
  std::vector<double> out(centroids.size(), median);
  if (!scatter.scattered() || centroids.empty()) return out;
  const double lc = scatter.correlation_length;
  std::optional<CorrelatedNormalField> field;
  if (lc > 0.0) {
    Vec3 lo = centroids[0], hi = centroids[0];
    for (const auto& c : centroids)
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], c[d]), hi[d] = std::max(hi[d], c[d]);
    field.emplace(dims, lc, scatter.seed, lo, hi);
  }
  const auto ne = static_cast<std::ptrdiff_t>(centroids.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t e = 0; e < ne; ++e) {
    const double z =
        field ? field->at(centroids[e]) : hashed_normal(scatter.seed, position_key(centroids[e]));
    // The normal CDF maps z to (0, 1); clamp away from 0 and 1 where erfc underflows.
    const double u = std::clamp(normal_cdf(z), 0x1.0p-53, 1.0 - 0x1.0p-53);
    out[e] = weibull_quantile(median, scatter.modulus, u);
  }
  return out;
}

} // namespace shockfrac::solid
