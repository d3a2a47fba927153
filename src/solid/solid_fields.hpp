// VTK-ready copies of the solid's mesh and fields (built on demand for output; SI units).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace shockfrac::solid {

struct SolidFields {
  std::vector<double> points;             // xyz per node (axisymmetric: (x, r, 0)), m
  std::vector<std::int64_t> connectivity; // node indices per cell
  std::vector<std::int64_t> offsets;      // end offset of each cell in connectivity
  std::vector<std::uint8_t> types;        // VTK cell types: 3 line, 5 triangle, 10 tetra
  std::vector<double> displacement;       // 3 per node, m
  std::vector<double> velocity;           // 3 per node (half step), m/s
  std::vector<double> stress;   // 6 per cell: xx yy zz xy yz xz (axi: xx rr tt xr 0 0), Pa
  std::vector<double> sigma1;   // per cell, Pa
  std::vector<double> damage;   // per cell, D
  std::vector<double> eroded;   // per cell, 0 or 1
  std::vector<double> strength; // per cell, sigma_star (Pa) of a statistical specimen; else empty
};

/// The cells with keep[e] != 0 and the nodes they use (in their order): a rank's piece of a
/// partitioned solid (design.md 6).
SolidFields restrict_to_cells(const SolidFields& all, std::span<const std::uint8_t> keep);

} // namespace shockfrac::solid
