// Load transfer: star pressures at the crossings, found through a StarIndex, inverse-distance
// weights.
#include "coupling/load_transfer.hpp"

#include "coupling/fluid_solid_riemann.hpp"
#include "coupling/parallel_faces.hpp"
#include "coupling/solver_adapters.hpp"
#include "coupling/star_index.hpp"

#include <algorithm>
#include <cmath>

namespace shockfrac::coupling {

std::vector<InterfaceStar> interface_stars(const Intersector& x, const fluid::FluidSolver& fluid,
                                           const Surface& motion, InterfaceOrder order) {
  const StiffenedGas& eos = fluid.eos();
  const double p_min = fluid.star_pressure_floor();
  const auto faces = x.interface_faces();
  std::vector<InterfaceStar> all(faces.size());
  const bool parallel = fluid.grid().parallel() && faces.size() > 1024;
  for_each_face(std::ptrdiff_t(faces.size()), parallel, [&](std::ptrdiff_t k) {
    const InterfaceCrossing& f = faces[std::size_t(k)];
    if (!f.matched) return;
    const fluid::Primitive q = fluid.cell_state(f.fluid_cell);
    const Vec3 v = face_velocity(motion, f.hit.face, f.hit.bary);
    const Vec3& n = f.hit.normal;
    // e_face too: the crossing state needs it
    CrossedFace cf = crossed_face(f, v, x.corner_faces()[std::size_t(k)] != 0);
    fluid::WallStar s;
    if (order == InterfaceOrder::second) { // the flux's star state (fluid_solid_riemann.hpp)
      add_cells_behind(
          fluid.grid(), fluid.active(), f, [&](std::size_t c) { return fluid.cell_state(c); }, cf);
      wall_star(crossing_state(q, cf, eos), cf, eos, p_min, &s);
    } else {
      wall_star(q, cf, eos, p_min, &s);
    }
    const double c = eos.sound_speed(s.rho, s.p);
    all[std::size_t(k)] = {f.hit.point, n, s.p, s.rho * c};
  });
  std::vector<InterfaceStar> out; // the matched faces' stars, in face order
  out.reserve(faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k)
    if (faces[k].matched) out.push_back(all[k]);
  return out;
}

namespace {

// The inverse-distance average of star pressures and impedances at a point x.
struct InverseDistanceAverage {
  Vec3 x;
  double eps2; // m^2, added to the squared distances (a star at x has a finite weight)
  double weight = 0.0, p = 0.0, impedance = 0.0;

  // Adds the star when it lies within r2 (m^2) of x.
  void add(const InterfaceStar& st, double r2) {
    const double d2 = std::pow(st.point[0] - x[0], 2) + std::pow(st.point[1] - x[1], 2) +
                      std::pow(st.point[2] - x[2], 2);
    if (d2 > r2) return;
    const double w = 1.0 / (d2 + eps2);
    weight += w;
    p += w * st.p;
    impedance += w * st.impedance;
  }
};

} // namespace

GaussLoads gauss_loads(std::span<const solid::SurfaceFace> faces,
                       std::span<const InterfaceStar> stars, double bin, double p_reference) {
  std::unique_ptr<StarIndex> index;
  return gauss_loads(faces, stars, bin, p_reference, index);
}

GaussLoads gauss_loads(std::span<const solid::SurfaceFace> faces,
                       std::span<const InterfaceStar> stars, double bin, double p_reference,
                       std::unique_ptr<StarIndex>& kept) {
  std::size_t total = 0;
  for (const auto& f : faces) total = std::max<std::size_t>(total, f.first_gauss + f.n_gauss);
  GaussLoads out{std::vector<double>(total, 0.0), std::vector<double>(total, 0.0)};
  if (stars.empty()) return out;
  if (!kept || !kept->indexes(stars, bin)) kept = std::make_unique<StarIndex>(stars, bin);
  const StarIndex& index = *kept;
  const double eps2 = 1e-6 * bin * bin;
  const std::ptrdiff_t n = std::ptrdiff_t(faces.size());
  // Every Gauss point on its own (the same sums in any order of the points).
#pragma omp parallel if (n > 256)
  {
    std::vector<std::uint32_t> near; // the facing stars of the coarse cells around a point
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const solid::SurfaceFace& f = faces[std::size_t(k)];
      auto facing = [&](const InterfaceStar& st) { // normals within 70 degrees
        return st.normal[0] * f.normal[0] + st.normal[1] * f.normal[1] +
                   st.normal[2] * f.normal[2] >=
               0.34;
      };
      for (int g = 0; g < f.n_gauss; ++g) {
        const Vec3& x = f.gauss[g].x;
        if (!index.any_near(x)) continue; // e.g. crack faces far from any crossing
        // Rings of 1, 2, 4 and 8 bins until one holds a facing star: the first two bin by bin,
        // the larger ones from the coarse cells' stars (fewer than the ring's bins).
        InverseDistanceAverage average{x, eps2};
        near.clear();
        for (int ring = 1; ring <= StarIndex::max_ring && average.weight == 0.0; ring *= 2) {
          const double r2 = std::pow(ring * bin, 2);
          if (ring > 2) {
            if (ring == 4) // once
              index.for_each_in_coarse_cells(x, [&](std::uint32_t s) {
                if (facing(stars[s])) near.push_back(s);
              });
            for (const std::uint32_t s : near) average.add(stars[s], r2);
            continue;
          }
          index.for_each_in_ring(x, ring, [&](std::uint32_t s) {
            if (facing(stars[s])) average.add(stars[s], r2);
          });
        }
        if (average.weight > 0.0) {
          out.p[f.first_gauss + g] = average.p / average.weight - p_reference;
          out.impedance[f.first_gauss + g] = average.impedance / average.weight;
        }
      }
    }
  }
  return out;
}

} // namespace shockfrac::coupling
