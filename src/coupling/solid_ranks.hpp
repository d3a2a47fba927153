// What the coupling needs of a solid partitioned over a distributed run's ranks (design.md 6):
// the integrator steps this rank's piece (owned and ghost elements) and loads its wetted faces,
// while the intersector sees the whole wetted surface, whose nodes the pieces' owners send.
// run/ implements it over par (only src/par and src/run call MPI). Collective: every rank makes
// the same calls.
#pragma once

#include "coupling/solver_adapters.hpp"
#include "solid/solid_model.hpp"

#include <span>

namespace shockfrac::coupling {

class SolidRanks {
public:
  virtual ~SolidRanks() = default;
  /// One solid step of every piece; topology_changed when an element eroded on any rank (the
  /// piece's wetted faces are then already those of the new whole surface).
  virtual solid::StepReport step(double dt) = 0;
  /// The whole body's wetted surface (the one-rank faces and node numbering) at the piece's
  /// displacements u and velocities v (the piece's dofs), each node's values from its owner.
  virtual const Surface& surface_at(std::span<const double> u, std::span<const double> v) = 0;
};

} // namespace shockfrac::coupling
