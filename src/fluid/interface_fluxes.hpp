// Embedded-boundary hooks (physics.md 3.2): the view of the stage state and the residual terms
// that the coupling sees, the faces between active and inactive cells, and the InterfaceFluxes
// interface the stepper calls once per Runge-Kutta stage before the regular residual's sweep.
#pragma once

#include "fluid/grid.hpp"
#include "fluid/stiffened_gas.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace shockfrac::fluid {

/// The fluid state of one RK stage: primitives (rho, u, v, w, p) at every storage index, ghost
/// layers filled by the boundary conditions, and the active flag (1 fluid, 0 inside the body).
struct FluidState {
  const Grid& grid;
  const StiffenedGas& eos;
  std::array<std::span<const double>, 5> primitive;
  std::span<const std::uint8_t> active;
  /// Floor of the wall star pressures (Pa; physics.md 6.3): p_min with the cavitation cut-off,
  /// -infinity with none.
  double p_star_min = -std::numeric_limits<double>::infinity();

  Primitive at(std::size_t cell) const {
    return {primitive[0][cell], primitive[1][cell], primitive[2][cell], primitive[3][cell],
            primitive[4][cell]};
  }
};

/// A term of dU/dt (conserved per volume and time) of one cell (storage index).
struct CellTerm {
  std::size_t cell = 0;
  Conserved dudt{};
};

/// The interface's terms of dU/dt, in the order added; the stage update adds each cell's terms,
/// in that order, to the cell's regular residual (inactive cells are ignored).
struct Residual {
  std::vector<CellTerm> terms;

  void add(std::size_t cell, const Conserved& dudt) { terms.push_back({cell, dudt}); }
  /// Adds the contribution of `flux` (global frame, per area and time, along +axis) through the
  /// lower (side -1) or upper (side +1) face of `cell`: dU/dt -= side * flux * A / V.
  void add_face_flux(const Grid& grid, std::size_t cell, int axis, int side,
                     const Conserved& flux) {
    terms.push_back(face_term(grid, cell, axis, side, flux));
  }
  /// The term that add_face_flux adds.
  static CellTerm face_term(const Grid& grid, std::size_t cell, int axis, int side,
                            const Conserved& flux) {
    const double w = -double(side) * grid.face_weight(axis, grid.coordinates(cell)[axis], side);
    return {cell, {w * flux.rho, w * flux.mx, w * flux.my, w * flux.mz, w * flux.E}};
  }
};

/// A face between an active (fluid) cell and an inactive neighbour along `axis`; `side` is +1 if
/// the inactive cell is the upper neighbour, -1 if the lower.
struct InterfaceFace {
  std::size_t fluid_cell = 0;
  std::size_t inactive_cell = 0;
  int axis = 0;
  int side = 1;
};

/// Rotates a face-frame vector (normal, tangential 1, tangential 2 = the axes after `axis`
/// cyclically) into the global frame.
inline Conserved from_face_frame(const Conserved& f, int axis) {
  std::array<double, 3> m{};
  m[axis] = f.mx;
  m[(axis + 1) % 3] = f.my;
  m[(axis + 2) % 3] = f.mz;
  return {f.rho, m[0], m[1], m[2], f.E};
}

/// Implemented by the coupling: adds the fluxes through the faces between active and inactive
/// cells (no regular flux crosses them) to the stage residual, as terms of their fluid cells.
class InterfaceFluxes {
public:
  virtual ~InterfaceFluxes() = default;
  virtual void add_fluxes(const FluidState& state, double t_stage, Residual& residual) = 0;
};

} // namespace shockfrac::fluid
