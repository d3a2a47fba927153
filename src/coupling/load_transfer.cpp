// Load transfer: star pressures at the crossings, binned, inverse-distance weights.
#include "coupling/load_transfer.hpp"

#include "coupling/fluid_solid_riemann.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace shockfrac::coupling {

std::vector<InterfaceStar> interface_stars(const Intersector& x, const fluid::FluidSolver& fluid,
                                           const Surface& motion) {
  const StiffenedGas& eos = fluid.eos();
  const double p_min = fluid.star_pressure_floor();
  std::vector<InterfaceStar> out;
  out.reserve(x.interface_faces().size());
  for (const InterfaceCrossing& f : x.interface_faces()) {
    if (!f.matched) continue;
    const fluid::Primitive q = fluid.cell_state(f.fluid_cell);
    const Vec3 v = face_velocity(motion, f.hit.face, f.hit.bary);
    const Vec3& n = f.hit.normal;
    CrossedFace cf;
    cf.n_wall = n;
    cf.u_wall = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
    fluid::WallStar s;
    wall_star(q, cf, eos, p_min, &s);
    const double c = eos.sound_speed(s.rho, s.p);
    out.push_back({f.hit.point, n, s.p, s.rho * c});
  }
  return out;
}

GaussLoads gauss_loads(std::span<const solid::SurfaceFace> faces,
                       std::span<const InterfaceStar> stars, double bin, double p_reference) {
  std::size_t total = 0;
  for (const auto& f : faces) total = std::max<std::size_t>(total, f.first_gauss + f.n_gauss);
  GaussLoads out{std::vector<double>(total, 0.0), std::vector<double>(total, 0.0)};
  if (stars.empty()) return out;
  // The bin index triple packed into one key, 21 bits per axis: distinct bins never share a key
  // (a lossy hash would sum a bin's stars twice when two bins of a ring collide).
  auto pack = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    constexpr std::int64_t half = std::int64_t(1) << 20;
    auto field = [](std::int64_t v) {
      return std::uint64_t(std::clamp(v + half, std::int64_t(0), 2 * half - 1));
    };
    return (field(i) << 42) | (field(j) << 21) | field(k);
  };
  auto key = [bin, pack](const Vec3& x, int dx, int dy, int dz) {
    return pack(std::int64_t(std::floor(x[0] / bin)) + dx,
                std::int64_t(std::floor(x[1] / bin)) + dy,
                std::int64_t(std::floor(x[2] / bin)) + dz);
  };
  constexpr int max_ring = 8;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> bins;
  // Coarse bins of max_ring bins (from the bin indices, so that they hold exactly max_ring^3
  // bins). The 3 x 3 (x 3) coarse cells around a point hold every star within the largest ring:
  // without any, the point skips the search (crack faces far from any crossing); the rings of
  // 4 and 8 bins search them instead of up to 17^3 bins.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> coarse;
  auto coarse_key = [bin, pack](const Vec3& x, int dx, int dy, int dz) {
    auto coarse_index = [&](double c) {
      const auto b = std::int64_t(std::floor(c / bin));
      return (b >= 0 ? b : b - (max_ring - 1)) / max_ring; // floor division
    };
    return pack(coarse_index(x[0]) + dx, coarse_index(x[1]) + dy, coarse_index(x[2]) + dz);
  };
  bool planar = true; // (x, r) or (x, y) problems: every star at z = 0, no search along z
  for (std::size_t s = 0; s < stars.size(); ++s) {
    bins[key(stars[s].point, 0, 0, 0)].push_back(std::uint32_t(s));
    coarse[coarse_key(stars[s].point, 0, 0, 0)].push_back(std::uint32_t(s));
    planar = planar && stars[s].point[2] == 0.0;
  }
  const double eps2 = 1e-6 * bin * bin;
  std::vector<std::uint32_t> near; // the stars of the coarse cells around a point
  const int zr = planar ? 0 : 1;   // coarse cells searched along z
  for (const auto& f : faces) {
    for (int g = 0; g < f.n_gauss; ++g) {
      const Vec3& x = f.gauss[g].x;
      // The coarse cells around x; their stars only when the rings of 1 and 2 bins find none.
      auto coarse_cells = [&](auto&& visit) {
        for (int dz = -zr; dz <= zr; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              if (const auto it = coarse.find(coarse_key(x, dx, dy, dz)); it != coarse.end())
                if (visit(it->second)) return;
      };
      bool any = false;
      coarse_cells([&](const std::vector<std::uint32_t>&) {
        any = true;
        return true; // stop at the first
      });
      if (!any) continue;
      double wsum = 0.0, psum = 0.0, zsum = 0.0;
      auto facing = [&](const InterfaceStar& st) { // normals within 70 degrees
        return st.normal[0] * f.normal[0] + st.normal[1] * f.normal[1] +
                   st.normal[2] * f.normal[2] >=
               0.34;
      };
      // Inverse-distance weight of a star within r2 (the callers keep those that face the way).
      auto add = [&](const InterfaceStar& st, double r2) {
        const double d2 = std::pow(st.point[0] - x[0], 2) + std::pow(st.point[1] - x[1], 2) +
                          std::pow(st.point[2] - x[2], 2);
        if (d2 > r2) return;
        const double w = 1.0 / (d2 + eps2);
        wsum += w;
        psum += w * st.p;
        zsum += w * st.impedance;
      };
      near.clear();
      for (int ring = 1; ring <= max_ring && wsum == 0.0; ring *= 2) {
        const double r2 = std::pow(ring * bin, 2);
        if (ring > 2) {  // the coarse cells' stars: fewer than the ring's bins
          if (ring == 4) // once, and only the stars that face the same way
            coarse_cells([&](const std::vector<std::uint32_t>& c) {
              for (const std::uint32_t s : c)
                if (facing(stars[s])) near.push_back(s);
              return false;
            });
          for (const std::uint32_t s : near) add(stars[s], r2);
          continue;
        }
        const int zring = planar && x[2] == 0.0 ? 0 : ring;
        for (int dz = -zring; dz <= zring; ++dz)
          for (int dy = -ring; dy <= ring; ++dy)
            for (int dx = -ring; dx <= ring; ++dx)
              if (const auto it = bins.find(key(x, dx, dy, dz)); it != bins.end())
                for (const std::uint32_t s : it->second)
                  if (facing(stars[s])) add(stars[s], r2);
      }
      if (wsum > 0.0) {
        out.p[f.first_gauss + g] = psum / wsum - p_reference;
        out.impedance[f.first_gauss + g] = zsum / wsum;
      }
    }
  }
  return out;
}

} // namespace shockfrac::coupling
