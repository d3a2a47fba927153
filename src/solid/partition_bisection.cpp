// Recursive coordinate bisection (partition_bisection.hpp).
#include "solid/partition_bisection.hpp"

#include <algorithm>
#include <numeric>

namespace shockfrac::solid {
namespace {

void bisect(std::span<const Vec3> x, std::span<std::uint32_t> ids, int first, int parts,
            std::vector<std::int32_t>& part) {
  if (parts == 1) {
    for (const auto i : ids) part[i] = first;
    return;
  }
  Vec3 lo = x[ids[0]], hi = x[ids[0]];
  for (const auto i : ids)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[i][k]), hi[k] = std::max(hi[k], x[i][k]);
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
  const int left = parts / 2;
  const std::size_t cut = ids.size() * left / parts;
  std::sort(ids.begin(), ids.end(), [&](std::uint32_t a, std::uint32_t b) {
    return x[a][axis] < x[b][axis] || (x[a][axis] == x[b][axis] && a < b);
  });
  bisect(x, ids.first(cut), first, left, part);
  bisect(x, ids.subspan(cut), first + left, parts - left, part);
}

} // namespace

std::vector<std::int32_t> bisect_points(std::span<const Vec3> points, int parts) {
  std::vector<std::int32_t> part(points.size(), 0);
  std::vector<std::uint32_t> ids(points.size());
  std::iota(ids.begin(), ids.end(), 0u);
  if (!ids.empty()) bisect(points, ids, 0, std::max(1, parts), part);
  return part;
}

} // namespace shockfrac::solid
