// The embedded-boundary intersector (physics.md 3.2): the grid edges between neighbouring cell
// centres that cross the wetted surface (crossing point, outward normal, solid velocity there),
// and the active/inactive classification of every cell by ray parity along x. Rays along each
// axis are binned exactly on the grid rows (every face is tested only against the rows its
// bounding box covers). Cheap refresh from the known crossings every step; full re-search when
// the topology changes or the surface moved more than a fraction of a cell since the last one.
#pragma once

#include "core/state_archive.hpp"
#include "coupling/moving_surface.hpp"
#include "coupling/rank_exchange.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace shockfrac::coupling {

/// The fluid cells as the intersector sees them: interior cell centres per axis (ascending; one
/// centre 0 on an inactive axis) and the map (i, j, k) -> storage index = offset + sum i_a
/// stride_a (so that flags are indexed like the fluid's fields, ghosts included).
struct Lattice {
  Geometry geometry = Geometry::three_d;
  SymmetryPlanes symmetry{}; // 3d: which lower sides are symmetry planes
  std::array<std::vector<double>, 3> centre;
  std::size_t offset = 0;
  std::array<std::ptrdiff_t, 3> stride{1, 1, 1};
  std::size_t storage = 0; // number of storage cells (flags array size)
  // A distributed run's box (design.md 6; global_centre empty on one rank): the global index of
  // centre[a][0], the whole grid's centres, and the lattice indices [own_lo, own_hi) of the
  // rank's own cells (the rest is the margin of ghost layers on the cut sides).
  std::array<int, 3> first{0, 0, 0}, own_lo{0, 0, 0}, own_hi{0, 0, 0};
  std::array<std::vector<double>, 3> global_centre;

  std::array<int, 3> cells() const {
    return {int(centre[0].size()), int(centre[1].size()), int(centre[2].size())};
  }
  std::size_t index(int i, int j, int k) const {
    return offset + std::size_t(i * stride[0] + j * stride[1] + k * stride[2]);
  }
  /// Index along `axis` of the interior cell with storage index `cell` (ghost layers make the
  /// strides larger than the interior counts, so no plain modulo by the cell count).
  int axis_index(std::size_t cell, int axis) const {
    const std::ptrdiff_t rel = std::ptrdiff_t(cell - offset);
    if (axis == 0) return int(rel % stride[1]);
    if (axis == 1) return int((rel % stride[2]) / stride[1]);
    return int(rel / stride[2]);
  }
  /// A dense lattice without ghosts (tests): stride 1, nx, nx ny.
  static Lattice dense(Geometry g, std::array<std::vector<double>, 3> centres);
};

/// Where a surface face crosses a grid edge.
struct SurfaceHit {
  std::uint32_t face = 0;
  Vec3 bary{};     // barycentric weights on the face (for the refresh)
  Vec3 point{};    // m
  Vec3 normal{};   // unit, out of the solid
  Vec3 velocity{}; // solid velocity (m/s), interpolated from the nodal velocities
};

/// A face between an active (fluid) cell and an inactive neighbour, with the crossing nearest the
/// fluid cell. side = +1: the inactive cell is the upper neighbour along `axis`.
struct InterfaceCrossing {
  std::size_t fluid_cell = 0;
  std::size_t inactive_cell = 0;
  int axis = 0;
  int side = 1;
  double theta = 0.5;  // |x_G - x_i| / |x_j - x_i| along the edge, in [0, 1]
  bool matched = true; // false: no crossing found on this edge (fallback: the face midpoint)
  SurfaceHit hit{};
};

class Intersector {
public:
  /// min_gap_cells: fluid gaps narrower than this many cells stay inactive (fluid_reach.hpp).
  /// `ranks` (with a lattice of a box, Lattice::global_centre set): a distributed run, where the
  /// classification is the whole grid's (intersector_ranks.cpp) and interface_faces() keeps the
  /// faces whose fluid cell the rank owns.
  explicit Intersector(Lattice lattice, double research_fraction = 0.25, int min_gap_cells = 4,
                       const RankExchange* ranks = nullptr);

  /// Full search and classification: ray parity, then the fluid cells the grid cannot fill from
  /// the far field are closed (fluid_reach.hpp). Cells inactive before and active now are listed
  /// in swept().
  void search(const Surface& surface);
  /// Refreshes points, normals and wall velocities from the known crossings, or runs a full search
  /// when `topology_changed`, on the first call, or when a node moved more than
  /// research_fraction x (smallest cell width) since the last search. Returns true on a search.
  bool update(const Surface& surface, bool topology_changed = false);

  const Lattice& lattice() const { return lattice_; }
  /// 1 fluid, 0 inside the body; storage-indexed (ghosts: 1).
  std::span<const std::uint8_t> active() const { return active_; }
  std::span<const InterfaceCrossing> interface_faces() const { return faces_; }
  /// Parallel to interface_faces(): 1 where the face's fluid cell is a corner (wall_corners.hpp).
  std::span<const std::uint8_t> corner_faces() const { return corner_; }
  /// A distributed run: each interface face's place in the one-rank order of interface_faces()
  /// (a sort key, unique over the ranks), parallel to interface_faces().
  std::span<const double> global_order() const { return order_; }
  std::span<const std::size_t> swept() const { return swept_; }
  /// Interior cells classified inactive, and their total volume weight (sum of dx dy dz; in
  /// axisymmetry per radian, r dx dr).
  std::size_t inactive_cells() const { return inactive_; }
  /// Cells outside the body that the last search kept inactive (narrow gaps, closed pockets).
  std::size_t closed_cells() const { return closed_; }
  double inactive_volume() const;
  int searches() const { return searches_; }
  /// Active/inactive pairs with no crossing on their own edge (the surface within round-off of
  /// a centre): borrowed from the adjacent edge on the same ray, or (unmatched) the face midpoint.
  std::size_t borrowed() const { return borrowed_; }
  std::size_t unmatched() const { return unmatched_; }

  /// Checkpoint (physics.md 6.6): flags, crossings, swept cells and the last search's positions.
  /// Saved or restored through `io` (core::StateSaver or StateLoader; defined in
  /// coupling_state.cpp).
  template <class Io, class Self>
  static void visit_state(Io& io, Self& self);

private:
  struct EdgeHits {
    std::size_t lower = 0, upper = 0;
    int axis = 0;
    SurfaceHit near_lower, near_upper;
  };
  /// Rays along `axis` over `lattice`: parity flags into `classify` and the crossed edges into
  /// `edges` (each skipped when null).
  static void cast_rays(const Lattice& lattice, const Surface& s, int axis,
                        std::vector<std::uint8_t>* classify, std::vector<EdgeHits>* edges);
  void build_interface();
  /// A distributed run: the whole grid's closing (fluid_reach.hpp) over the inactive cells' box
  /// of every rank, applied to this lattice; returns the cells it closed (the whole grid's).
  std::size_t close_across_ranks(const Surface& s);
  /// A distributed run: keeps the faces whose fluid cell the rank owns, with their global order.
  void keep_own_faces(std::size_t edge_faces);
  void refresh(const Surface& s);
  void mark_corners(); // corner_ from faces_

  Lattice lattice_;
  double research_fraction_ = 0.25;
  int min_gap_cells_ = 4;
  double min_width_ = 0.0;
  std::vector<std::uint8_t> active_;
  std::vector<EdgeHits> edges_;
  std::vector<InterfaceCrossing> faces_;
  std::vector<std::uint8_t> corner_; // corner_faces(), from faces_ (not checkpointed)
  std::vector<std::uint32_t> corner_order_;
  std::vector<double> order_; // distributed runs: global_order()
  const RankExchange* ranks_ = nullptr;
  std::vector<std::size_t> swept_;
  std::vector<Vec3> x_search_;
  std::size_t faces_at_search_ = 0, inactive_ = 0, closed_ = 0, unmatched_ = 0, borrowed_ = 0;
  int searches_ = 0;
};

} // namespace shockfrac::coupling
