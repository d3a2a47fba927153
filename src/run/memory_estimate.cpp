// estimate_memory: counts from the options times the bytes each array takes per cell, element or
// node (the fluid's from fluid::estimated_bytes_per_cell; the solid's from SolidModel::Impl,
// mesh.hpp and NonlocalAverage; the outputs' from write_fluid_fields / write_solid_fields and
// io/vtk.cpp), checked against measured peaks in tests/regression/run/test_memory_estimate.cpp.
#include "run/memory_estimate.hpp"

#include "fluid/fluid_solver.hpp"
#include "fluid/grid.hpp"
#include "solid/gmsh_io.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <numbers>
#include <omp.h>

namespace shockfrac::run {
namespace {

constexpr double MB = 1048576.0;

// Resident bytes of this process now (/proc/self/statm: pages).
double resident_bytes() {
  std::ifstream in("/proc/self/statm");
  double size = 0, resident = 0;
  if (!(in >> size >> resident)) return 0;
  return resident * 4096.0;
}

struct SolidCount {
  double elements = 0, nodes = 0;
  int nodes_per_element = 3, components = 2;
  double element_measure = 0; // m^3 (3d), m^2 (axisymmetric meridian), m (1d) per element
};

// MSH 4.1 ASCII: the line after $Nodes / $Elements starts "blocks count ...": the counts.
SolidCount counted_in_msh(const std::string& file, bool three_d) {
  SolidCount c;
  std::ifstream in(file);
  double nodes = 0, elements = 0;
  for (std::string line; std::getline(in, line) && (nodes == 0 || elements == 0);) {
    if (line.starts_with("$Nodes") || line.starts_with("$Elements")) {
      double blocks = 0, count = 0;
      if (!(in >> blocks >> count)) break;
      (line.starts_with("$Nodes") ? nodes : elements) = count;
    }
  }
  // The element count includes boundary faces (about 2 / h of them per volume element's h^3):
  // an upper bound that is close for fine meshes.
  c.elements = elements, c.nodes = nodes;
  c.nodes_per_element = three_d ? 4 : 3;
  c.components = three_d ? 3 : 2;
  return c;
}

// Gmsh's tetrahedra at target size h: about 4.7 per h^3 and one node per 5 elements (measured
// on the cylinder slice, h = 0.2 to 0.35 mm: 4.6-4.8 and 4.7-5.3).
constexpr double tets_per_h3 = 4.7, tets_per_node = 5.0;
// What Gmsh keeps resident once initialised and used (measured: the slice's peak at 20,000
// tetrahedra less the program and the arrays).
constexpr double gmsh_working_bytes = 32 * MB;

// A .geo body, before Gmsh meshes it at h: the ellipsoid (ellipse in (x, r)) inscribed in the
// geometry's bounding box, filled as the cylinder is.
SolidCount counted_in_geo(const solid::SolidOptions& s, bool three_d) {
  const auto [lo, hi] = solid::file_bounding_box(s.body.file);
  const double h = s.h, dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
  SolidCount c;
  c.nodes_per_element = three_d ? 4 : 3;
  c.components = three_d ? 3 : 2;
  if (three_d) {
    c.elements = tets_per_h3 * (std::numbers::pi / 6 * dx * dy * dz) / (h * h * h);
    c.nodes = c.elements / tets_per_node;
  } else {
    c.elements = (std::numbers::pi / 4 * dx * dy) / (h * h / 2);
    c.nodes = c.elements / 2;
  }
  return c;
}

SolidCount counted(const solid::SolidOptions& s, Geometry g) {
  const bool three_d = g == Geometry::three_d;
  SolidCount c;
  if (s.body.shape == solid::BodyShape::gmsh) {
    c = solid::is_geometry_file(s.body.file) ? counted_in_geo(s, three_d)
                                             : counted_in_msh(s.body.file, three_d);
  } else {
    const double L = s.body.length, R = 0.5 * s.body.diameter, h = s.h;
    auto cells = [h](double extent) { return std::max(1.0, std::round(extent / h)); };
    if (g == Geometry::one_d) {
      c.elements = cells(L), c.nodes = c.elements + 1;
      c.nodes_per_element = 2, c.components = 1;
    } else if (g == Geometry::axisymmetric) {
      c.elements = 2 * cells(L) * cells(R), c.nodes = (cells(L) + 1) * (cells(R) + 1);
    } else {
      const double part = std::numbers::pi * R * R * L / s.body.symmetry.factor();
      c.elements = tets_per_h3 * part / (h * h * h);
      c.nodes = c.elements / tets_per_node;
      c.nodes_per_element = 4, c.components = 3;
    }
  }
  const double h = s.h;
  c.element_measure = three_d ? h * h * h / tets_per_h3 : g == Geometry::one_d ? h : h * h / 2;
  return c;
}

// Neighbours of an element within the nonlocal length l (physics.md 6.1): the kernel's support
// over the element size, mirror images across the slice's symmetry planes included.
double nonlocal_neighbours(const solid::SolidOptions& s, Geometry g, const SolidCount& c) {
  if (s.damage.regularization.type != solid::Regularization::nonlocal) return 0;
  const double l = s.damage.regularization.length;
  const double support = g == Geometry::three_d ? 4.0 / 3.0 * std::numbers::pi * l * l * l
                         : g == Geometry::one_d ? 2 * l
                                                : std::numbers::pi * l * l;
  return std::min(c.elements, std::max(1.0, support / c.element_measure));
}

// SolidModel::Impl per element (operators, masses, volumes, damage state, nonlocal sums, release
// rates, bulk viscosity) and the mesh's connectivity, adjacency and bins; per node the positions,
// masses and the dof vectors (u, v, f_ext, inverse mass, one internal force per thread).
double solid_bytes(const SolidCount& c, double neighbours) {
  const int threads = omp_get_max_threads();
  // Neighbour entries: 8 bytes (uint32 + float), times 0.92 for the supports cut by the body's
  // surface (measured: 7.0-7.9 bytes per nominal neighbour at l / h = 2.5 and 5).
  const double per_element = 220 + 24.0 * c.nodes_per_element + 0.92 * 8 * neighbours;
  const double per_node = 48 + 8.0 * c.components * (4 + threads);
  return c.elements * per_element + c.nodes * per_node;
}

// write_solid_fields: SolidFields (connectivity and offsets as int64, 9 cell values, 3 vectors
// per node) and the VTK blob (floats, grown by doubling).
double solid_output_bytes(const SolidCount& c) {
  const double per_element = 8.0 * (c.nodes_per_element + 1) + 1 + 9 * 8 +
                             1.5 * (9 * 4 + 8.0 * (c.nodes_per_element + 1) + 1);
  const double per_node = 9 * 8 + 1.5 * (6 * 4 + 3 * 8);
  return c.elements * per_element + c.nodes * per_node;
}

} // namespace

MemoryEstimate estimate_memory(const io::CaseOptions& c) {
  MemoryEstimate m;
  m.program = resident_bytes();
  double fluid_cells = 0, fluid_storage = 0, steps = 0;
  if (c.has_fluid) {
    const fluid::Grid grid(c.geometry, c.fluid.grid);
    m.fluid_cells = grid.interior_cells();
    fluid_cells = double(grid.interior_cells());
    fluid_storage = double(grid.storage_cells());
    m.fluid = fluid::estimated_bytes_per_cell(grid) * fluid_cells;
    // write_fluid_fields: p, rho, velocity, active as doubles, then 6 floats per cell in the VTK
    // blob (grown by doubling) and the float copy of one field.
    m.output += fluid_cells * (6 * 8 + 1.5 * 6 * 4 + 3 * 4);
    const double c0 = fluid::ambient_water(c.fluid).c0();
    steps = c.time.end / (c.fluid.cfl * grid.min_width() / (c0 * grid.dimensions()));
  }
  if (c.solid) {
    const SolidCount count = counted(*c.solid, c.geometry);
    m.solid_elements = static_cast<std::size_t>(count.elements);
    m.solid = solid_bytes(count, nonlocal_neighbours(*c.solid, c.geometry, count));
    if (c.geometry == Geometry::three_d || c.solid->body.shape == solid::BodyShape::gmsh)
      m.solid += gmsh_working_bytes;
    m.output += solid_output_bytes(count);
    if (!c.has_fluid) steps = 0; // the solid-only history is small next to the mesh
  }
  // The intersector's per-cell masks (storage cells).
  if (c.has_fluid && c.solid) m.coupling = fluid_storage * 2;
  // history.csv rows kept in memory: about 20 columns per step (or per history_every).
  if (c.output.history_every > 0 && c.time.end > 0)
    steps = std::min(steps, c.time.end / c.output.history_every);
  m.output += steps * 20 * 8;
  // A checkpoint (scheduled, or on SIGTERM / SIGINT) copies the evolving state into an archive
  // before it writes the file: at most the fluid's, the solid's and the coupling's arrays
  // (measured: 4.5 GB against 6.0 GB for the 3D slice at fluid h 0.05 mm, solid h 0.06 mm).
  m.checkpoint = m.fluid + m.solid + m.coupling;
  return m;
}

std::string memory_line(const MemoryEstimate& m) {
  return fmt::format("peak memory estimate: {:.0f} MB (fluid {:.0f} MB, solid {:.0f} MB, coupling "
                     "{:.0f} MB, output buffers {:.0f} MB, program {:.0f} MB); up to {:.0f} MB "
                     "while a checkpoint is written",
                     m.total() / MB, m.fluid / MB, m.solid / MB, m.coupling / MB, m.output / MB,
                     m.program / MB, m.with_checkpoint() / MB);
}

} // namespace shockfrac::run
