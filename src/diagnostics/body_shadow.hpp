// The body's shadow on the plane normal to x (physics.md 2.4, Eq. 20): the area over which the
// incident energy E_p is taken, weighted by the radial amplitude g(r)^2, from the solid mesh.
#pragma once

#include "solid/mesh.hpp"
#include "waveform/waveform_spec.hpp"

namespace shockfrac::diagnostics {

/// integral of g(r)^2 dA over the body's projection on the (y, z) plane (m^2), the whole body
/// (a 3D body cut by symmetry planes is mirrored about them). Axisymmetric: exact, from the
/// radial intervals the section covers; 3D: rasterised from the boundary faces (`cells` across
/// the larger extent).
double shadow_weighted_area(const solid::Mesh& mesh, waveform::RadialProfile profile,
                            int cells = 512);

} // namespace shockfrac::diagnostics
