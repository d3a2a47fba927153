// fluid_balance: physics.md 6.2 (the fluid's own balance, reported, not asserted).
#include "diagnostics/fluid_balance.hpp"

#include "fluid/boundary.hpp"

namespace shockfrac::diagnostics {

namespace {
struct Ambient {
  double rho, p, inv_rho_c2;
};
Ambient ambient(const fluid::FluidSolver& solver) {
  const auto& a = solver.options().ambient;
  const double c = solver.eos().sound_speed(a.rho, a.p);
  return {a.rho, a.p, 1.0 / (a.rho * c * c)};
}
} // namespace

double ambient_enthalpy(const fluid::FluidSolver& solver) {
  const auto& a = solver.options().ambient;
  return (solver.eos().internal_energy(a.p) + a.p) / a.rho;
}

FluidEnergy fluid_energy(const fluid::FluidSolver& solver) {
  const auto& grid = solver.grid();
  const Ambient a = ambient(solver);
  const fluid::IndexBox b = grid.interior();
  const auto active = solver.active();
  double acoustic = 0.0;
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) {
        const std::size_t c = grid.index(i, j, k);
        if (!active[c]) continue;
        const fluid::Primitive q = solver.cell_state(c);
        const double dp = q.p - a.p;
        acoustic += grid.volume(c) * (0.5 * dp * dp * a.inv_rho_c2 +
                                      0.5 * q.rho * (q.u * q.u + q.v * q.v + q.w * q.w));
      }
  const fluid::Totals totals = solver.totals();
  return {totals.energy, grid.full_domain_factor() * acoustic, totals.mass};
}

FluidEnergy far_field_outflow(const fluid::FluidSolver& solver) {
  const auto& grid = solver.grid();
  const auto& eos = solver.eos();
  const Ambient a = ambient(solver);
  const auto sides =
      fluid::resolve_sides(grid.geometry(), solver.options().boundary, grid.symmetry());
  const auto active = solver.active();
  FluidEnergy out;
  for (int side = 0; side < 2 * grid.dimensions(); ++side) {
    if (sides[std::size_t(side)] == fluid::SideCondition::slip_wall) continue;
    const int axis = side / 2, dir = side % 2 ? 1 : -1;
    // A distributed run's box (design.md 6): a side cut between boxes is no boundary.
    const int first = grid.offset()[axis], n = grid.cells_per_axis()[axis];
    if (dir < 0 ? first > 0 : first + n < grid.global_cells_per_axis()[axis]) continue;
    fluid::IndexBox b = grid.interior();
    if (dir < 0)
      b.hi[axis] = b.lo[axis] + 1;
    else
      b.lo[axis] = b.hi[axis] - 1;
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) {
          const std::size_t c = grid.index(i, j, k);
          if (!active[c]) continue;
          const fluid::Primitive q = solver.cell_state(c);
          const double un = dir * (axis == 0 ? q.u : axis == 1 ? q.v : q.w);
          const double area = grid.face_area(c, axis, dir);
          const double kinetic = 0.5 * q.rho * (q.u * q.u + q.v * q.v + q.w * q.w);
          out.total += area * (eos.internal_energy(q.p) + kinetic + q.p) * un;
          out.acoustic += area * (q.p - a.p) * un;
          out.mass += area * q.rho * un;
        }
  }
  const double f = grid.full_domain_factor();
  return {f * out.total, f * out.acoustic, f * out.mass};
}

} // namespace shockfrac::diagnostics
