// The peak memory a case needs, estimated from its options before anything is allocated; the one
// estimator behind `shockfrac check`'s memory lines and the preflight of `shockfrac run`.
#pragma once

#include "io/case_options.hpp"

#include <algorithm>
#include <cstddef>
#include <string>

namespace shockfrac::run {

struct MemoryEstimate {
  double program = 0;             // bytes resident before the case's arrays (code, libraries, Gmsh)
  double fluid = 0;               // fluid arrays (fluid::estimated_bytes_per_cell)
  double solid = 0;               // mesh, element and nodal arrays, nonlocal neighbour lists
  double coupling = 0;            // embedded-boundary masks and interface lists
  double output = 0;              // the VTK snapshot buffers and the history table
  double checkpoint = 0;          // a checkpoint's archive while it is written (at most)
  std::size_t fluid_cells = 0;    // interior cells
  std::size_t solid_elements = 0; // estimated for Gmsh meshes
  double total() const { return program + fluid + solid + coupling + output; }
  /// The peak while a checkpoint is written (the archive instead of the snapshot buffers).
  double with_checkpoint() const { return total() - output + std::max(output, checkpoint); }
  double case_bytes() const { return total() - program; } // what the case adds to the program
};

/// From the options alone (the fluid grid's axes; the solid count from the body and h, or from
/// the header of a Gmsh file); `program` is this process's resident size now.
MemoryEstimate estimate_memory(const io::CaseOptions& options);

/// "peak memory estimate: 312 MB (fluid 210 MB, solid 41 MB, ...)", for check and the log.
std::string memory_line(const MemoryEstimate& m);

} // namespace shockfrac::run
