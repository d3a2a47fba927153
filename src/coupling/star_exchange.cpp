// gather_stars: pack (order, point, normal, p, impedance), gather on every rank, sort by order.
#include "coupling/star_exchange.hpp"

#include <algorithm>
#include <numeric>

namespace shockfrac::coupling {

std::vector<InterfaceStar> gather_stars(const Intersector& x, const std::vector<InterfaceStar>& own,
                                        const RankExchange& ranks) {
  constexpr std::size_t width = 9;
  std::vector<double> packed;
  packed.reserve(width * own.size());
  const auto faces = x.interface_faces();
  const auto order = x.global_order();
  std::size_t s = 0; // interface_stars() skips the unmatched faces
  for (std::size_t f = 0; f < faces.size() && s < own.size(); ++f) {
    if (!faces[f].matched) continue;
    const InterfaceStar& st = own[s++];
    packed.insert(packed.end(), {order[f], st.point[0], st.point[1], st.point[2], st.normal[0],
                                 st.normal[1], st.normal[2], st.p, st.impedance});
  }
  const std::vector<double> all = ranks.all_gather(packed);
  const std::size_t n = all.size() / width;
  std::vector<std::size_t> by_order(n);
  std::iota(by_order.begin(), by_order.end(), std::size_t(0));
  std::sort(by_order.begin(), by_order.end(),
            [&](std::size_t a, std::size_t b) { return all[width * a] < all[width * b]; });
  std::vector<InterfaceStar> stars(n);
  for (std::size_t m = 0; m < n; ++m) {
    const double* v = all.data() + width * by_order[m];
    stars[m] = {{v[1], v[2], v[3]}, {v[4], v[5], v[6]}, v[7], v[8]};
  }
  return stars;
}

} // namespace shockfrac::coupling
