// The finite-volume operator (physics.md 3.1): primitives and admissibility, ghost states, and the
// residual dU/dt of MUSCL + Riemann-flux faces with the axisymmetric source, computed slab by
// slab (a slab: one x-row in 2D; in 3D a block of y-rows of one z-plane, swept along z; the
// kernels run over a whole slab), then row by row with the Runge-Kutta stage update and the next
// primitives fused in. Each cell's limited slope along each axis is computed once.
// Faces between an active and an inactive cell carry no flux; inactive cells do not change.
// The cavitation cut-off (physics.md 6.3) clips every new stage state on the way.
#pragma once

#include "core/state_archive.hpp"
#include "fluid/boundary.hpp"
#include "fluid/fields.hpp"
#include "fluid/fluid_options.hpp"
#include "fluid/grid.hpp"
#include "fluid/interface_fluxes.hpp"
#include "fluid/stiffened_gas.hpp"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace shockfrac::fluid {

/// Limited slopes of the left and right cells of a row of faces, per primitive field (storage
/// order): left[field][m] and right[field][m] for face m.
struct SlopeRows {
  std::array<const double*, 5> left{}, right{};
};

/// "No cell": returned by FvOperator::prepare when every active cell is admissible.
inline constexpr std::size_t npos_cell = std::size_t(-1);

/// What the cavitation cut-off did in one stage update (physics.md 6.3).
struct StageClip {
  long cells = 0;                     // active cells clipped to p_min
  double lift_volume = 0.0;           // Pa m3: sum of (p_min - p) x cell volume (computed domain)
  std::size_t first_cell = npos_cell; // storage index of a clipped cell, if asked for
};

/// One Runge-Kutta stage update, with d and e already multiplied by dt (RK4 keeps no stage
/// state: its primitives are computed directly; SSP-RK3 has no accumulator):
///   rk4_first: acc = U0 + e R, new = U0 + d R        rk4_mid: acc += e R, new = U0 + d R
///   rk4_last:  U0 = new = acc + d R                    ssp_first: stage = new = U0 + d R
///   ssp_stage: stage = new = a U0 + b stage + d R     ssp_last: U0 = new = a U0 + b stage + d R
enum class StageKind { rk4_first, rk4_mid, rk4_last, ssp_first, ssp_stage, ssp_last };
struct StageUpdate {
  StageKind kind = StageKind::rk4_first;
  double a = 0.0, b = 0.0, d = 0.0, e = 0.0;
  Fields* u0 = nullptr;
  Fields* stage = nullptr;
  Fields* acc = nullptr;
};

class FvOperator {
public:
  FvOperator(const Grid& grid, const StiffenedGas& eos, const SchemeOptions& scheme,
             const SideConditions& sides, const Primitive& ambient,
             const CavitationOptions& cavitation);

  /// Active flags per storage cell (1 fluid, 0 inactive); ghosts count as active.
  void set_active(std::span<const std::uint8_t> active);
  /// Whether the blocks (3D: a column of y-rows of one slab) whose stencils meet no inactive cell
  /// skip the active flags (the default; the same bits either way, tests compare the two), and
  /// how many blocks do at the last set_active().
  void set_fast_path(bool on) { fast_path_ = on; }
  std::size_t fast_blocks() const;
  /// The far field's exterior state for the ghosts filled from now on (empty: the ambient),
  /// evaluated once per boundary cell and kept until the next call.
  void set_far_field(FarFieldState exterior) {
    far_field_ = std::move(exterior);
    far_field_states_.filled = false;
  }
  /// A distributed run's halo exchange, started before the boundary ghosts are filled and
  /// finished after (null: none).
  void set_halo(HaloExchange* halo) { halo_ = halo; }

  /// Primitives of `u` on the interior, then the ghost layers. Returns the storage index of the
  /// first active interior cell that is non-finite or has rho <= 0 or p + p_inf <= 0, or npos.
  std::size_t prepare(const Fields& u);
  /// The primitive fields of the current stage state (ghosts filled).
  const Fields& primitive() const { return w_[cur_]; }

  /// Residual of the current primitives into `r` (storage-indexed; inactive cells get 0).
  void residual(Fields& r);
  /// Residual and the stage update in one pass (no residual array); the primitives of the new
  /// stage state are computed on the way (double-buffered) and checked like prepare().
  /// `terms` (sorted by cell; the embedded boundary's) add to their cells' residuals, each
  /// cell's in order, after the regular fluxes.
  std::size_t residual_and_update(const StageUpdate& update, std::span<const CellTerm> terms = {});
  /// The cut-off's work in the last residual_and_update() (zero with model none).
  const StageClip& last_clip() const { return clip_; }
  /// Whether stage updates look for a clipped cell to report in StageClip::first_cell.
  void find_first_clip(bool on) { find_first_ = on; }
  /// Checkpoint (physics.md 6.6): both primitive buffers, which one is current, the clip search;
  /// saved or restored through `io` (core::StateSaver or StateLoader; fluid_state.cpp).
  template <class Io, class Self>
  static void visit_state(Io& io, Self& self);

private:
  struct Workspace {
    std::vector<double> data;
  };
  template <class Sink>
  void sweep(Sink&& sink);
  template <class Sink>
  void slab_range(int s_begin, int s_end, int j0, int rows, Workspace& ws, Sink& sink);
  /// Fluxes of n faces along `axis` from c0, with the MUSCL slopes of their cells precomputed
  /// (or null: computed on the way); `masked`: their stencils may meet inactive cells.
  void face_fluxes(std::size_t c0, std::ptrdiff_t off, int n, int axis, std::array<double*, 5> f,
                   const SlopeRows* slopes, bool masked) const;
  /// MUSCL slopes along `stride` of the n cells from c0 (consecutive in x) into out[field].
  void slopes_along(std::size_t c0, std::ptrdiff_t stride, int n, std::array<double*, 5> out) const;
  void ensure_workspaces();
  std::size_t finish(long bad);
  // Per-thread cut-off tallies (padded: no false sharing), reduced into clip_ after a stage.
  struct alignas(64) ThreadClip {
    StageClip clip;
  };
  void reset_clips();
  void reduce_clips();
  void add_row_clip(std::size_t c, long cells, double lift_vx, std::size_t first);

  const Grid& grid_;
  StiffenedGas eos_;
  SchemeOptions scheme_;
  SideConditions sides_;
  Primitive ambient_;
  FarFieldState far_field_;
  FarFieldStates far_field_states_; // far_field_ at the far-field sides' boundary cells
  HaloExchange* halo_ = nullptr;
  std::array<Fields, 2> w_; // primitives of the current and the next stage state
  int cur_ = 0;
  CellArray act_;
  // Per 3D column of block_rows_ y-rows (one column in 1D and 2D) and slab, column-major: whether
  // the slab's stencils there meet no inactive cell (the sweep then skips the active flags).
  std::vector<std::uint8_t> block_all_active_;
  std::vector<Workspace> workspaces_;
  int slabs_ = 1, block_rows_ = 1, columns_ = 1, outer_ = -1;
  bool fast_path_ = true;
  bool cutoff_ = false;    // the cut-off clips stage states
  double p_min_ = 0.0;     // Pa, the cut-off's floor
  double p_face_lo_ = 0.0; // Pa, the lowest admissible reconstructed face pressure
  bool find_first_ = false;
  std::vector<ThreadClip> thread_clips_;
  StageClip clip_;
};

} // namespace shockfrac::fluid
