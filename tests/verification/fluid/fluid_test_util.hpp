// Helpers of the fluid verification tests: small option builders, initial fields, L1 norms.
#pragma once

#include "fluid/fluid_solver.hpp"

#include <cmath>
#include <vector>

namespace shockfrac::fluid::testing {

inline FluidOptions options(Geometry g, std::vector<double> min, std::vector<double> max,
                            double h) {
  FluidOptions o;
  o.geometry = g;
  o.grid.min = std::move(min);
  o.grid.max = std::move(max);
  o.grid.h = h;
  o.initial.type = InitialType::ambient;
  return o;
}

/// The conserved fields of the primitive state `at(x)` at every storage cell's centre.
template <class PrimitiveAt>
Fields conserved_fields(const Grid& grid, const StiffenedGas& eos, PrimitiveAt&& at) {
  Fields u = make_fields(grid.storage_cells());
  for (std::size_t c = 0; c < grid.storage_cells(); ++c) {
    const Conserved q = to_conserved(at(grid.centre(c)), eos);
    u[0][c] = q.rho, u[1][c] = q.mx, u[2][c] = q.my, u[3][c] = q.mz, u[4][c] = q.E;
  }
  return u;
}

/// Runs to time t_end with the solver's CFL step (the last step lands on t_end).
inline int run_to(FluidSolver& s, double t_end) {
  int steps = 0;
  while (s.time() < t_end * (1 - 1e-14)) {
    s.advance(std::min(s.stable_dt(), t_end - s.time()));
    ++steps;
  }
  return steps;
}

inline double order(double e_coarse, double e_fine, double ratio = 2.0) {
  return std::log(e_coarse / e_fine) / std::log(ratio);
}

} // namespace shockfrac::fluid::testing
