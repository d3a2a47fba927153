// NonlocalAverage: neighbour lists from uniform bins, the revolved weight, pruning
// (physics.md 6.1).
#include "solid/nonlocal_average.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <omp.h>

namespace shockfrac::solid {

double revolved_weight(double dx, double r_e, double r_f, double revolved_volume, double length) {
  const double l2 = length * length;
  const double a = dx * dx + r_e * r_e + r_f * r_f, b = 2.0 * r_e * r_f;
  const double c = 1.0 - a / l2, k = b / l2; // w = (c + k cos theta)^2 where d < l
  if (b <= 0.0) return c > 0.0 ? revolved_volume * c * c : 0.0;
  const double q = (a - l2) / b; // d < l  <=>  cos theta > q
  if (q >= 1.0) return 0.0;
  const double t = q <= -1.0 ? std::numbers::pi : std::acos(q);
  const double st = std::sin(t), ct = std::cos(t);
  const double ring = 2.0 * c * c * t + 4.0 * c * k * st + k * k * (t + st * ct);
  return revolved_volume / (2.0 * std::numbers::pi) * ring;
}

namespace {

using Point = std::array<double, 3>;

struct Bins {
  int dim = 3;
  Point lo{};
  double size = 1.0;
  std::array<int, 3> n{1, 1, 1};
  std::vector<std::uint32_t> start, items; // CSR: bin -> elements

  int coord(double x, int k) const {
    return std::clamp(static_cast<int>(std::floor((x - lo[k]) / size)), 0, n[k] - 1);
  }
  std::uint32_t index(const std::array<int, 3>& i) const {
    return static_cast<std::uint32_t>((i[2] * n[1] + i[1]) * n[0] + i[0]);
  }
};

Bins make_bins(std::span<const Point> x, int dim, double size) {
  Bins b;
  b.dim = dim;
  b.size = size;
  Point hi{};
  for (int k = 0; k < 3; ++k) b.lo[k] = hi[k] = x.empty() ? 0.0 : x[0][k];
  for (const auto& p : x)
    for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  for (int k = 0; k < dim; ++k)
    b.n[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - b.lo[k]) / size)));
  const std::size_t nb = std::size_t(b.n[0]) * b.n[1] * b.n[2];
  if (nb > std::size_t(1) << 31)
    throw InputError(fmt::format("solid.damage.regularization.length: {} m makes {} bins; expected "
                                 "a length of at least the element size",
                                 size, nb));
  b.start.assign(nb + 1, 0);
  std::vector<std::uint32_t> of(x.size());
  for (std::size_t e = 0; e < x.size(); ++e) {
    std::array<int, 3> i{0, 0, 0};
    for (int k = 0; k < dim; ++k) i[k] = b.coord(x[e][k], k);
    of[e] = b.index(i);
    ++b.start[of[e] + 1];
  }
  for (std::size_t i = 0; i < nb; ++i) b.start[i + 1] += b.start[i];
  b.items.resize(x.size());
  std::vector<std::uint32_t> fill(b.start.begin(), b.start.end() - 1);
  for (std::size_t e = 0; e < x.size(); ++e) b.items[fill[of[e]]++] = static_cast<std::uint32_t>(e);
  return b;
}

/// Mirror images across the symmetry planes of a 3D slice: sign patterns of (y, z).
std::vector<std::array<double, 2>> mirrors(const Mesh& mesh) {
  bool y = false, z = false;
  for (const auto& f : mesh.faces)
    y |= f.tag == FaceTag::symmetry_y, z |= f.tag == FaceTag::symmetry_z;
  std::vector<std::array<double, 2>> m{{1.0, 1.0}};
  if (y) m.push_back({-1.0, 1.0});
  if (z) m.push_back({1.0, -1.0});
  if (y && z) m.push_back({-1.0, -1.0});
  return m;
}

} // namespace

NonlocalAverage::NonlocalAverage(const Mesh& mesh, std::span<const Point> x,
                                 std::span<const double> volumes, double length) {
  if (!(length > 0.0) || !std::isfinite(length))
    throw InputError(fmt::format("solid.damage.regularization.length: {} m is invalid; expected "
                                 "a positive length",
                                 length));
  const std::size_t ne = x.size();
  const int dim = mesh.type == ElementType::bar2 ? 1 : (mesh.type == ElementType::tri3 ? 2 : 3);
  const bool axisymmetric = mesh.type == ElementType::tri3;
  const Bins bins = make_bins(x, dim, length);
  const auto images = dim == 3 ? mirrors(mesh) : std::vector<std::array<double, 2>>{{1.0, 1.0}};
  const double l2 = length * length;

  // The list of element e: every f with min over images of |image(x_e) - x_f| < l, weights summed
  // over the images (symmetric in e and f, as pruning needs).
  auto gather = [&](std::size_t e, std::vector<std::pair<std::uint32_t, double>>& out) {
    out.clear();
    for (const auto& m : images) {
      const Point q{x[e][0], m[0] * x[e][1], m[1] * x[e][2]};
      if ((m[0] < 0 && std::abs(q[1]) >= length) || (m[1] < 0 && std::abs(q[2]) >= length))
        continue;
      std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
      for (int k = 0; k < dim; ++k)
        lo[k] = bins.coord(q[k] - length, k), hi[k] = bins.coord(q[k] + length, k);
      for (int k2 = lo[2]; k2 <= hi[2]; ++k2)
        for (int k1 = lo[1]; k1 <= hi[1]; ++k1)
          for (int k0 = lo[0]; k0 <= hi[0]; ++k0) {
            const auto b = bins.index({k0, k1, k2});
            for (auto j = bins.start[b]; j < bins.start[b + 1]; ++j) {
              const auto f = bins.items[j];
              double d2 = 0.0;
              for (int k = 0; k < dim; ++k) d2 += (q[k] - x[f][k]) * (q[k] - x[f][k]);
              if (d2 >= l2) continue;
              const double w =
                  axisymmetric ? revolved_weight(q[0] - x[f][0], q[1], x[f][1], volumes[f], length)
                               : volumes[f] * nonlocal_kernel(d2, l2);
              out.emplace_back(f, w);
            }
          }
    }
    std::sort(out.begin(), out.end());
    std::size_t n = 0; // merge the images of one element
    for (std::size_t i = 0; i < out.size(); ++i)
      if (n > 0 && out[n - 1].first == out[i].first)
        out[n - 1].second += out[i].second;
      else
        out[n++] = out[i];
    out.resize(n);
  };

  // Two passes over the lists (count, then fill), each element's list gathered on its thread.
  auto for_each_list = [&](auto&& use) {
#pragma omp parallel
    {
      std::vector<std::pair<std::uint32_t, double>> list;
#pragma omp for schedule(dynamic, 256)
      for (std::ptrdiff_t e = 0; e < static_cast<std::ptrdiff_t>(ne); ++e) {
        gather(e, list);
        use(static_cast<std::size_t>(e), list);
      }
    }
  };
  live_.assign(ne, 0);
  for_each_list(
      [&](std::size_t e, const auto& list) { live_[e] = static_cast<std::uint32_t>(list.size()); });
  start_.assign(ne + 1, 0);
  for (std::size_t e = 0; e < ne; ++e) start_[e + 1] = start_[e] + live_[e];
  neighbour_.resize(start_[ne]);
  weight_.resize(start_[ne]);
  total_.assign(ne, 0.0);
  for_each_list([&](std::size_t e, const auto& list) {
    double total = 0.0;
    for (std::size_t i = 0; i < list.size(); ++i) {
      neighbour_[start_[e] + i] = list[i].first;
      weight_[start_[e] + i] = static_cast<float>(list[i].second);
      total += weight_[start_[e] + i];
    }
    total_[e] = total;
  });

  nbins_ = bins.n;
  bin_.resize(ne);
  for (std::size_t b = 0; b + 1 < bins.start.size(); ++b)
    for (auto j = bins.start[b]; j < bins.start[b + 1]; ++j) bin_[bins.items[j]] = b;
  // Until the first finished pass every element may exceed.
  reach_max_.assign(bins.start.size() - 1, std::numeric_limits<double>::infinity());
}

void NonlocalAverage::remove(std::uint32_t e) {
  const std::uint64_t b = start_[e], n = b + live_[e];
  for (std::uint64_t j = b; j < n; ++j) {
    const auto f = neighbour_[j];
    if (f == e) continue;
    const std::uint64_t fb = start_[f], fn = fb + live_[f];
    auto* first = neighbour_.data() + fb;
    auto* it = std::lower_bound(first, neighbour_.data() + fn, e);
    if (it == neighbour_.data() + fn || *it != e) continue;
    const auto i = static_cast<std::uint64_t>(it - neighbour_.data());
    std::move(neighbour_.begin() + i + 1, neighbour_.begin() + fn, neighbour_.begin() + i);
    std::move(weight_.begin() + i + 1, weight_.begin() + fn, weight_.begin() + i);
    --live_[f];
    double total = 0.0;
    for (std::uint64_t k = fb; k + 1 < fn; ++k) total += weight_[k];
    total_[f] = total;
  }
  live_[e] = 0;
  total_[e] = 0.0;
}

void NonlocalAverage::reserve_threads(int threads) {
  const auto n = static_cast<std::size_t>(std::max(1, threads));
  if (thread_max_.size() < n)
    thread_max_.resize(
        n, std::vector<double>(reach_max_.size(), -std::numeric_limits<double>::infinity()));
}

void NonlocalAverage::start_pass() {
  for (auto& t : thread_max_)
    std::fill(t.begin(), t.end(), -std::numeric_limits<double>::infinity());
}

void NonlocalAverage::finish_pass() {
  finish_pass_share(0, 1);
  start_pass_share(0, 1);
}

void NonlocalAverage::finish_pass_share(int t, int team) {
  auto& bin_max = thread_max_[0];
  const std::size_t bins = bin_max.size();
  for (std::size_t b = bins * t / team; b < bins * (t + 1) / team; ++b)
    for (std::size_t i = 1; i < thread_max_.size(); ++i)
      bin_max[b] = std::max(bin_max[b], thread_max_[i][b]);
  if (team > 1) {
#pragma omp barrier
  }
  const auto& n = nbins_;
  for (int k2 = n[2] * t / team; k2 < n[2] * (t + 1) / team; ++k2)
    for (int k1 = 0; k1 < n[1]; ++k1)
      for (int k0 = 0; k0 < n[0]; ++k0) {
        double m = -std::numeric_limits<double>::infinity();
        for (int j2 = std::max(0, k2 - 1); j2 <= std::min(n[2] - 1, k2 + 1); ++j2)
          for (int j1 = std::max(0, k1 - 1); j1 <= std::min(n[1] - 1, k1 + 1); ++j1)
            for (int j0 = std::max(0, k0 - 1); j0 <= std::min(n[0] - 1, k0 + 1); ++j0)
              m = std::max(m, bin_max[(j2 * n[1] + j1) * n[0] + j0]);
        reach_max_[(k2 * n[1] + k1) * n[0] + k0] = m;
      }
  if (team > 1) {
#pragma omp barrier
  }
}

void NonlocalAverage::start_pass_share(int t, int team) {
  for (std::size_t i = 0; i < thread_max_.size(); ++i) {
    auto& bins = thread_max_[i];
    std::fill(bins.begin() + bins.size() * t / team, bins.begin() + bins.size() * (t + 1) / team,
              -std::numeric_limits<double>::infinity());
  }
}

std::vector<std::pair<std::uint32_t, double>> NonlocalAverage::list(std::size_t e) const {
  std::vector<std::pair<std::uint32_t, double>> out;
  for (std::uint64_t j = start_[e]; j < start_[e] + live_[e]; ++j)
    out.emplace_back(neighbour_[j], weight_[j]);
  return out;
}

} // namespace shockfrac::solid
