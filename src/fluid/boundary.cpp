// Ghost-cell boundary conditions on the primitive fields.
#include "fluid/boundary.hpp"

#include <algorithm>
#include <cmath>

namespace shockfrac::fluid {

SideConditions resolve_sides(Geometry geometry, const BoundaryOptions& options,
                             SymmetryPlanes symmetry) {
  const SideCondition far = options.far_field == FarField::non_reflecting
                                ? SideCondition::non_reflecting
                                : SideCondition::outflow;
  SideConditions s{far, far, far, far, far, far};
  for (int a = 1; a < 3; ++a)
    if (lower_side_is_symmetry(geometry, symmetry, a)) s[2 * a] = SideCondition::slip_wall;
  for (std::size_t i = 0; i < 6; ++i)
    if (options.sides[i]) s[i] = *options.sides[i];
  return s;
}

namespace {

// Ghost state for the far field from the interior cell next to the boundary; `sign` is the
// outward direction along `axis`. Isentropic Riemann invariants J = u_n +- 2 c / (gamma - 1): the
// outgoing one from inside, the incoming one of the exterior state; entropy and tangential
// velocity from inside (from the exterior on inflow).
Primitive characteristic_ghost(const Primitive& in, const Primitive& ext, const StiffenedGas& eos,
                               int axis, double sign) {
  const double g = eos.gamma, k = 2.0 / (g - 1.0);
  const double vel[3] = {in.u, in.v, in.w};
  const double ext_vel[3] = {ext.u, ext.v, ext.w};
  const double un = sign * vel[axis];
  const double c = eos.sound_speed(in.rho, in.p);
  const double c_ext = eos.sound_speed(ext.rho, ext.p);
  const double outgoing = un + k * c;
  const double incoming = sign * ext_vel[axis] - k * c_ext;
  const double ung = 0.5 * (outgoing + incoming);
  const double cg = std::max(0.25 * (g - 1.0) * (outgoing - incoming), 1e-3 * c);
  // Isentrope: rho ~ c^k and p + p_inf ~ c^(g k) = c^(k + 2), since k (g - 1) = 2.
  const double ratio = cg / c, rho_ratio = std::pow(ratio, k);
  const double rho = in.rho * rho_ratio;
  const double p = (in.p + eos.p_inf) * (rho_ratio * ratio * ratio) - eos.p_inf;
  double v[3] = {in.u, in.v, in.w};
  if (ung < 0.0) v[0] = ext.u, v[1] = ext.v, v[2] = ext.w; // inflow: the exterior's tangential
  v[axis] = sign * ung;
  return {rho, v[0], v[1], v[2], p};
}

} // namespace

void fill_ghosts(const Grid& grid, const SideConditions& sides, const Primitive& ambient,
                 const StiffenedGas& eos, Fields& w, const FarFieldState& exterior,
                 const SharedSides& shared, FarFieldStates* kept) {
  const auto n = grid.cells_per_axis();
  const auto g = grid.ghosts();
  auto far_side = [&](int a, int side) {
    return !shared[std::size_t(2 * a + side)] &&
           sides[std::size_t(2 * a + side)] == SideCondition::non_reflecting;
  };
  // The kept exterior states: the far-field sides' boundary cells, side by side, row by row.
  const bool keep = kept && exterior, reuse = keep && kept->filled;
  if (keep && !reuse) {
    std::size_t cells = 0;
    for (int a = 0; a < grid.dimensions(); ++a)
      for (int side = 0; side < 2; ++side)
        if (far_side(a, side)) cells += std::size_t(n[(a + 1) % 3]) * std::size_t(n[(a + 2) % 3]);
    kept->states.resize(cells);
  }
  std::size_t side_first = 0; // the side's first kept state
  for (int a = 0; a < grid.dimensions(); ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3; // the two other axes
    for (int side = 0; side < 2; ++side) {
      if (shared[std::size_t(2 * a + side)]) continue;
      const SideCondition cond = sides[std::size_t(2 * a + side)];
      const double sign = side == 0 ? -1.0 : 1.0;
      const int first = side == 0 ? g[a] : g[a] + n[a] - 1; // interior cell at the boundary
      Primitive* states = keep && far_side(a, side) ? kept->states.data() + side_first : nullptr;
#pragma omp parallel for if (grid.parallel()) schedule(static)
      for (int sc = g[c]; sc < g[c] + n[c]; ++sc) {
        for (int sb = g[b]; sb < g[b] + n[b]; ++sb) {
          std::array<int, 3> ijk{};
          ijk[b] = sb;
          ijk[c] = sc;
          ijk[a] = first;
          const std::size_t inner = grid.index(ijk[0], ijk[1], ijk[2]);
          const Primitive in{w[0][inner], w[1][inner], w[2][inner], w[3][inner], w[4][inner]};
          Primitive far = in;
          if (cond == SideCondition::non_reflecting) {
            Primitive ext = ambient;
            if (states) {
              Primitive& s = states[std::size_t(sc - g[c]) * std::size_t(n[b]) + (sb - g[b])];
              if (!reuse) s = exterior(grid.centre(inner));
              ext = s;
            } else if (exterior) {
              ext = exterior(grid.centre(inner));
            }
            far = characteristic_ghost(in, ext, eos, a, sign);
          }
          for (int m = 1; m <= Grid::ghost_layers; ++m) {
            ijk[a] = side == 0 ? first - m : first + m;
            const std::size_t ghost = grid.index(ijk[0], ijk[1], ijk[2]);
            if (cond == SideCondition::slip_wall) {
              ijk[a] = side == 0 ? first + m - 1 : first - m + 1;
              const std::size_t mirror = grid.index(ijk[0], ijk[1], ijk[2]);
              for (int q = 0; q < 5; ++q) w[q][ghost] = w[q][mirror];
              w[1 + a][ghost] = -w[1 + a][mirror];
            } else {
              w[0][ghost] = far.rho;
              w[1][ghost] = far.u;
              w[2][ghost] = far.v;
              w[3][ghost] = far.w;
              w[4][ghost] = far.p;
            }
          }
        }
      }
      if (states) side_first += std::size_t(n[b]) * std::size_t(n[c]);
    }
  }
  if (keep) kept->filled = true;
}

} // namespace shockfrac::fluid
