// Solver adapters of the coupling (physics.md 3.2).
#include "coupling/solver_adapters.hpp"

#include "coupling/parallel_faces.hpp"

#include <atomic>
#include <unordered_map>

namespace shockfrac::coupling {

Lattice make_lattice(const fluid::Grid& grid, bool box) {
  Lattice l;
  if (box) {
    l.geometry = grid.geometry();
    l.symmetry = grid.symmetry();
    const fluid::IndexBox held = grid.held(), inner = grid.interior();
    for (int a = 0; a < 3; ++a) {
      const auto global = grid.global_centres(a);
      l.global_centre[a].assign(global.begin(), global.end());
      if (a >= grid.dimensions()) {
        l.centre[a] = {0.0};
        l.global_centre[a] = {0.0};
        l.own_hi[a] = 1;
        continue;
      }
      l.first[a] = grid.offset()[a] - (inner.lo[a] - held.lo[a]);
      l.own_lo[a] = inner.lo[a] - held.lo[a];
      l.own_hi[a] = l.own_lo[a] + (inner.hi[a] - inner.lo[a]);
      l.centre[a].assign(global.begin() + l.first[a],
                         global.begin() + l.first[a] + (held.hi[a] - held.lo[a]));
    }
    l.offset = grid.index(held.lo[0], held.lo[1], held.lo[2]);
    l.stride = grid.strides();
    l.storage = grid.storage_cells();
    return l;
  }
  l.geometry = grid.geometry();
  l.symmetry = grid.symmetry();
  const auto n = grid.cells_per_axis();
  const auto g = grid.ghosts();
  for (int a = 0; a < 3; ++a) {
    if (a >= grid.dimensions()) {
      l.centre[a] = {0.0};
      continue;
    }
    for (int i = 0; i < n[a]; ++i) l.centre[a].push_back(grid.centre(a, g[a] + i));
  }
  l.offset = grid.index(g[0], g[1], g[2]);
  l.stride = grid.strides();
  l.storage = grid.storage_cells();
  return l;
}

SolidSurface surface_of(std::span<const solid::SurfaceFace> faces, Geometry solid_geometry) {
  SolidSurface out;
  Surface& s = out.surface;
  s.geometry = solid_geometry == Geometry::two_d ? Geometry::axisymmetric : solid_geometry;
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  for (const auto& f : faces) {
    std::array<std::uint32_t, 3> nodes{};
    for (int k = 0; k < f.n_nodes; ++k) {
      const std::uint32_t g = f.nodes[k];
      auto [it, fresh] = local.try_emplace(g, std::uint32_t(out.node_of.size()));
      if (fresh) out.node_of.push_back(g);
      nodes[k] = it->second;
    }
    s.faces.push_back(nodes);
    if (f.n_nodes == 1) s.normals.push_back(f.normal);
  }
  s.x.assign(out.node_of.size(), Vec3{});
  s.v.assign(out.node_of.size(), Vec3{});
  return out;
}

SolidSurface make_surface(const solid::SolidModel& solid, std::span<const double> u,
                          std::span<const double> v) {
  SolidSurface out = surface_of(solid.wetted_faces(), solid.geometry());
  move_surface(solid, u, v, out);
  return out;
}

void move_surface(const solid::SolidModel& solid, std::span<const double> u,
                  std::span<const double> v, SolidSurface& s) {
  const int nc = solid.components();
  const auto& nodes = solid.mesh().nodes;
  for (std::size_t k = 0; k < s.node_of.size(); ++k) {
    const std::size_t g = s.node_of[k];
    Vec3 x = nodes[g], w{};
    for (int c = 0; c < nc; ++c) {
      x[c] += u[g * nc + c];
      w[c] = v[g * nc + c];
    }
    s.surface.x[k] = x;
    s.surface.v[k] = w;
  }
}

void FiverFluxes::add_fluxes(const fluid::FluidState& state, double, fluid::Residual& residual) {
  const auto faces = x_.interface_faces();
  const auto corners = x_.corner_faces();
  const std::size_t first = residual.terms.size();
  residual.terms.resize(first + faces.size());
  std::atomic<std::size_t> clips{0};
  const bool parallel = state.grid.parallel() && faces.size() > 1024;
  for_each_face(std::ptrdiff_t(faces.size()), parallel, [&](std::ptrdiff_t k) {
    const InterfaceCrossing& f = faces[std::size_t(k)];
    const fluid::Primitive q = state.at(f.fluid_cell);
    CrossedFace cf = crossed_face(f, f.hit.velocity, corners[std::size_t(k)] != 0);
    if (order_ == InterfaceOrder::second)
      add_cells_behind(
          state.grid, state.active, f, [&](std::size_t c) { return state.at(c); }, cf);
    fluid::WallStar star;
    const fluid::Conserved F = interface_flux(q, cf, order_, state.eos, state.p_star_min, &star);
    if (star.floored) ++clips;
    // F is along e_face = side e_axis; the residual wants the flux along +axis.
    const double s = double(f.side);
    residual.terms[first + std::size_t(k)] =
        fluid::Residual::face_term(state.grid, f.fluid_cell, f.axis, f.side,
                                   {s * F.rho, s * F.mx, s * F.my, s * F.mz, s * F.E});
  });
  star_clips_ += clips;
  faces_done_ += faces.size();
}

} // namespace shockfrac::coupling
