// Finite-volume residual: vectorized face kernels (MUSCL + flux in the face frame) and the fused
// slab sweep with the Runge-Kutta stage update.
#include "fluid/fv_operator.hpp"

#include "fluid/cavitation.hpp"
#include "fluid/flux.hpp"
#include "fluid/reconstruction.hpp"
#include "fluid/slab_workspace.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <omp.h>
#include <type_traits>

namespace shockfrac::fluid {
namespace {

using Index = std::ptrdiff_t;

// The faces below and above a row of cells along one axis: flux rows (five fields) and their
// weights (face area / cell volume).
struct FaceRows {
  std::array<double*, 5> lo, hi;
  double w_lo = 0.0, w_hi = 0.0;
};

// The residual of a row of n cells into out (physics.md 3.1): the x faces fx[field][0 .. n]
// (face m below cell m) and the faces along the other axes.
template <std::size_t Axes>
inline void row_residual(const std::array<double*, 5>& out, const std::array<double*, 5>& fx,
                         const double* __restrict xlo, const double* __restrict xhi,
                         const std::array<FaceRows, Axes>& other, int n) {
  for (int q = 0; q < 5; ++q) {
    double* __restrict o = out[q];
    const double* __restrict f = fx[q];
    std::array<const double*, Axes> lo, hi;
    for (std::size_t k = 0; k < Axes; ++k) lo[k] = other[k].lo[q], hi[k] = other[k].hi[q];
#pragma omp simd
    for (int i = 0; i < n; ++i) {
      double v = f[i] * xlo[i] - f[i + 1] * xhi[i];
      for (std::size_t k = 0; k < Axes; ++k)
        v += other[k].w_lo * lo[k][i] - other[k].w_hi * hi[k][i];
      o[i] = v;
    }
  }
}

// The limited slopes of the left and right cells of a row of faces.
inline SlopeRows slope_rows(const FieldRows& left, const FieldRows& right) {
  SlopeRows p;
  for (int q = 0; q < 5; ++q) p.left[q] = left[q], p.right[q] = right[q];
  return p;
}

// Where the cells' active flags come from: the stored flags (1 or 0 per storage cell, a
// `const double*`), or AllActive for a slab whose stencils meet no inactive cell (every flag 1:
// the masks fold away, the results are the same bit for bit).
struct AllActive {};

template <class T>
inline T ld(const double* p) {
  if constexpr (std::is_same_v<T, double>) {
    return *p;
  } else {
    return simd::load(p);
  }
}
template <class T>
inline void st(double* p, T v) {
  if constexpr (std::is_same_v<T, double>) {
    *p = v;
  } else {
    simd::store(p, v);
  }
}

template <class T>
inline T flag(const double* act, Index c) {
  return ld<T>(act + c);
}
template <class T>
inline T flag(AllActive, Index) {
  return T{} + 1.0;
}
inline const double* shift(const double* act, Index c) {
  return act + c;
}
inline AllActive shift(AllActive, Index) {
  return {};
}

// The five primitive fields seen in the face frame of one axis, and the flux outputs.
struct FaceFrame {
  const double* rho;
  const double* un;
  const double* ut1;
  const double* ut2;
  const double* p;
  double* f0;
  double* fn;
  double* f1;
  double* f2;
  double* f4;
  // Limited slopes along the face normal, precomputed (or null: computed here): of the left
  // cell of face m at left[field][m], of the right cell at right[field][m]; face-frame order.
  std::array<const double*, 5> slope_l{}, slope_r{};
};

template <class T>
inline FaceState<T> cell_state(const FaceFrame& q, Index c) {
  return {ld<T>(q.rho + c), ld<T>(q.un + c), ld<T>(q.ut1 + c), ld<T>(q.ut2 + c), ld<T>(q.p + c)};
}

// The five face-frame fields, each mapped by `f` (a pointer to the field's first value).
template <class T, class F>
inline FaceState<T> per_field(const FaceFrame& q, F&& f) {
  return {f(q.rho), f(q.un), f(q.ut1), f(q.ut2), f(q.p)};
}

// Per face (lane): a where m is set, else b.
template <class T, class M>
inline FaceState<T> selected(M m, const FaceState<T>& a, const FaceState<T>& b) {
  using simd::select_;
  return {select_(m, a.rho, b.rho), select_(m, a.u, b.u), select_(m, a.v, b.v),
          select_(m, a.w, b.w), select_(m, a.p, b.p)};
}

// `rec` where `use` (1 or 0) allows it and it is admissible (rho > 0, p >= p_lo), else `alt`.
// p_lo: the cut-off's p_min (physics.md 6.3: a face state below it falls back to the cell
// average), or the first double above -p_inf (then p >= p_lo exactly when p + p_inf > 0).
template <class T>
[[gnu::always_inline]] inline FaceState<T>
admissible_or(const FaceState<T>& rec, const FaceState<T>& alt, T use, double p_lo) {
  using namespace simd;
  return selected(and_(and_(rec.rho > 0.0, rec.p >= p_lo), use > 0.5), rec, alt);
}

template <Limiter L, class T, class A>
void face_states(const FaceFrame& q, A act, Index c, Index off, int m, double p_lo, FaceState<T>& l,
                 FaceState<T>& r);

// MP5's van Leer fallback next to inactive cells, out of line: inlined, it would crowd the
// registers of the MP5 kernel (measured 10-25 % slower).
template <class T, class A>
[[gnu::noinline]] void muscl_fallback_states(const FaceFrame& q, A act, Index c, Index off, int m,
                                             double p_lo, FaceState<T>& l, FaceState<T>& r) {
  face_states<Limiter::van_leer, T>(q, act, c, off, m, p_lo, l, r);
}

// Left and right states of the T-many faces (T = double: one; simd::vd: simd::lanes) between
// cells c - off and c (physics.md 3.1). MUSCL: a side whose three-cell stencil meets an
// inactive cell stays first order. MP5: a side whose five-cell stencil meets one falls back to
// van Leer MUSCL. Inadmissible reconstructions (p < p_lo) fall back to the cell values.
template <Limiter L, class T, class A>
inline void face_states(const FaceFrame& q, A act, Index c, Index off, int m, double p_lo,
                        FaceState<T>& l, FaceState<T>& r) {
  const Index cm = c - off, cmm = c - 2 * off, cp = c + off;
  if constexpr (L == Limiter::none) {
    l = cell_state<T>(q, cm);
    r = cell_state<T>(q, c);
  } else if constexpr (L == Limiter::mp5) {
    const Index cm3 = c - 3 * off, cp2 = c + 2 * off;
    const T inner = flag<T>(act, cmm) * flag<T>(act, cm) * flag<T>(act, c) * flag<T>(act, cp);
    const T full_l = inner * flag<T>(act, cm3), full_r = inner * flag<T>(act, cp2);
    if (std::is_same_v<A, AllActive> || simd::all_(full_l * full_r > 0.5)) {
      l = cell_state<T>(q, cm);
      r = cell_state<T>(q, c);
    } else {
      muscl_fallback_states<T>(q, act, c, off, m, p_lo, l, r);
      // Faces whose stencils are whole keep the cell values, as they would without neighbours
      // in the vector that need the fallback.
      const auto whole = full_l * full_r > 0.5;
      l = selected(whole, cell_state<T>(q, cm), l);
      r = selected(whole, cell_state<T>(q, c), r);
    }
    const FaceState<T> l5 = per_field<T>(q, [&](const double* a) {
      return mp5_face<T>(ld<T>(a + cm3), ld<T>(a + cmm), ld<T>(a + cm), ld<T>(a + c),
                         ld<T>(a + cp));
    });
    const FaceState<T> r5 = per_field<T>(q, [&](const double* a) {
      return mp5_face<T>(ld<T>(a + cp2), ld<T>(a + cp), ld<T>(a + c), ld<T>(a + cm),
                         ld<T>(a + cmm));
    });
    l = admissible_or(l5, l, full_l, p_lo);
    r = admissible_or(r5, r, full_r, p_lo);
  } else {
    const FaceState<T> lc = cell_state<T>(q, cm), rc = cell_state<T>(q, c);
    FaceState<T> sl, sr; // limited slopes of the left and right cells
    if (q.slope_l[0]) {
      auto at = [&](const std::array<const double*, 5>& s) {
        return FaceState<T>{ld<T>(s[0] + m), ld<T>(s[1] + m), ld<T>(s[2] + m), ld<T>(s[3] + m),
                            ld<T>(s[4] + m)};
      };
      sl = at(q.slope_l);
      sr = at(q.slope_r);
    } else {
      sl = per_field<T>(q, [&](const double* a) {
        const T x = ld<T>(a + cm);
        return limited_slope<L, T>(x - ld<T>(a + cmm), ld<T>(a + c) - x);
      });
      sr = per_field<T>(q, [&](const double* a) {
        const T x = ld<T>(a + c);
        return limited_slope<L, T>(ld<T>(a + cp) - x, x - ld<T>(a + cm));
      });
    }
    const FaceState<T> lr{lc.rho + 0.5 * sl.rho, lc.u + 0.5 * sl.u, lc.v + 0.5 * sl.v,
                          lc.w + 0.5 * sl.w, lc.p + 0.5 * sl.p};
    const FaceState<T> rr{rc.rho - 0.5 * sr.rho, rc.u - 0.5 * sr.u, rc.v - 0.5 * sr.v,
                          rc.w - 0.5 * sr.w, rc.p - 0.5 * sr.p};
    l = admissible_or(lr, lc, flag<T>(act, cmm) * flag<T>(act, c), p_lo);
    r = admissible_or(rr, rc, flag<T>(act, cm) * flag<T>(act, cp), p_lo);
  }
}

// HLLC fluxes of T-many consecutive faces, the first between cells c - off and c; outputs go
// to index m. Faces next to an inactive cell carry no flux.
template <Limiter L, class T, class A>
inline void hllc_faces(const FaceFrame& q, A act, Index c, Index off, double g, double pinf,
                       double p_lo, int m) {
  FaceState<T> l, r;
  face_states<L, T>(q, act, c, off, m, p_lo, l, r);
  const FaceFlux<T> f = hllc<T>(l, r, g, pinf);
  const T mask = flag<T>(act, c - off) * flag<T>(act, c);
  st<T>(q.f0 + m, mask * f.rho);
  st<T>(q.fn + m, mask * f.mn);
  st<T>(q.f1 + m, mask * f.mt1);
  st<T>(q.f2 + m, mask * f.mt2);
  st<T>(q.f4 + m, mask * f.E);
}

// Limited slopes along `stride` of the n cells c0 .. c0 + n - 1 (consecutive in x), each field
// into out[field][0 .. n - 1].
template <Limiter L>
void cell_slopes(const Fields& w, Index c0, Index stride, int n, std::array<double*, 5> out) {
  for (int f = 0; f < 5; ++f) {
    const double* a = w[f].data() + c0;
    double* __restrict s = out[f];
    auto lanes_at = [&](int k) {
      const simd::vd x = simd::load(a + k);
      simd::store(s + k, limited_slope<L, simd::vd>(x - simd::load(a + k - stride),
                                                    simd::load(a + k + stride) - x));
    };
    int k = 0;
    for (; k + simd::lanes <= n; k += simd::lanes) lanes_at(k);
    if (k < n && n >= simd::lanes) // the tail as the last whole vector (see face_kernel)
      lanes_at(n - simd::lanes);
    else
      for (; k < n; ++k)
        s[k] = limited_slope<L, double>(a[k] - a[k - stride], a[k + stride] - a[k]);
  }
}

// Fluxes through n faces along `axis`; face m lies between cells c0 + m - off and c0 + m. The
// velocity is rotated into the face frame by choosing the normal and tangential components.
template <Limiter L, FluxScheme S, class A>
void face_kernel(const Fields& w, A act, Index c0, Index off, int n, int axis,
                 const StiffenedGas eos, double p_lo, std::array<double*, 5> f,
                 const SlopeRows* slopes) {
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  FaceFrame q{w[0].data(), w[1 + axis].data(), w[1 + a1].data(), w[1 + a2].data(), w[4].data(),
              f[0],        f[1 + axis],        f[1 + a1],        f[1 + a2],        f[4]};
  if (slopes) {
    const std::array<int, 5> frame{0, 1 + axis, 1 + a1, 1 + a2, 4};
    for (int k = 0; k < 5; ++k) {
      q.slope_l[k] = slopes->left[frame[k]];
      q.slope_r[k] = slopes->right[frame[k]];
    }
  }
  if constexpr (S == FluxScheme::hllc) {
    int m = 0;
    for (; m + simd::lanes <= n; m += simd::lanes)
      hllc_faces<L, simd::vd, A>(q, act, c0 + m, off, eos.gamma, eos.p_inf, p_lo, m);
    // The tail as the last whole vector again (its faces are recomputed to the same bits): a
    // face then takes the vector arithmetic wherever a span ends, and the spans follow the
    // thread count in 3D.
    if (m < n && n >= simd::lanes)
      hllc_faces<L, simd::vd, A>(q, act, c0 + n - simd::lanes, off, eos.gamma, eos.p_inf, p_lo,
                                 n - simd::lanes);
    else
      for (; m < n; ++m)
        hllc_faces<L, double, A>(q, act, c0 + m, off, eos.gamma, eos.p_inf, p_lo, m);
  } else {
    for (int m = 0; m < n; ++m) {
      const Index c = c0 + m;
      FaceState<double> l, r;
      face_states<L, double>(q, act, c, off, m, p_lo, l, r);
      const Primitive pl{l.rho, l.u, l.v, l.w, l.p}, pr{r.rho, r.u, r.v, r.w, r.p};
      const Conserved flux =
          S == FluxScheme::exact ? exact_flux(pl, pr, eos) : roe_flux(pl, pr, eos);
      const double mask = flag<double>(act, c - off) * flag<double>(act, c);
      q.f0[m] = mask * flux.rho;
      q.fn[m] = mask * flux.mx;
      q.f1[m] = mask * flux.my;
      q.f2[m] = mask * flux.mz;
      q.f4[m] = mask * flux.E;
    }
  }
}

template <Limiter L, class A>
void dispatch_flux(FluxScheme s, const Fields& w, A act, Index c0, Index off, int n, int axis,
                   const StiffenedGas& eos, double p_lo, std::array<double*, 5> f,
                   const SlopeRows* slopes) {
  switch (s) {
  case FluxScheme::hllc:
    face_kernel<L, FluxScheme::hllc, A>(w, act, c0, off, n, axis, eos, p_lo, f, slopes);
    break;
  case FluxScheme::exact:
    face_kernel<L, FluxScheme::exact, A>(w, act, c0, off, n, axis, eos, p_lo, f, slopes);
    break;
  case FluxScheme::roe:
    face_kernel<L, FluxScheme::roe, A>(w, act, c0, off, n, axis, eos, p_lo, f, slopes);
    break;
  }
}

// The primitives (rho, u, v, w, p) of T-many cells from their conserved variables (physics.md
// 1.1).
template <class T>
inline void primitive_of(const std::array<T, 5>& u, double g, double pinf, std::array<T, 5>& w) {
  const T inv = 1.0 / u[0];
  w[0] = u[0];
  w[1] = u[1] * inv;
  w[2] = u[2] * inv;
  w[3] = u[3] * inv;
  w[4] = (g - 1.0) * (u[4] - 0.5 * (u[1] * w[1] + u[2] * w[2] + u[3] * w[3])) - g * pinf;
}

// The mask of the admissible primitive states: finite, rho > 0 and p + p_inf > 0.
template <class T>
inline auto admissible_of(const std::array<T, 5>& w, double pinf) {
  using namespace simd;
  const double inf = std::numeric_limits<double>::infinity();
  const auto rho_ok = and_(w[0] > 0.0, w[0] < inf);
  const auto p_ok = and_(w[4] + pinf > 0.0, w[4] < inf);
  return and_(and_(rho_ok, p_ok), abs_(w[1]) + abs_(w[2]) + abs_(w[3]) < inf);
}

// The cut-off's accounting of a run of cells (physics.md 6.3): its floor and whether to look
// for a clipped cell; filled by tally_row: the clipped cells, the sum of lift x vx (cell volume
// = vx vy vz) and the storage index of a clipped cell (when asked for, else npos_cell).
struct RowClip {
  double p_min = 0.0;
  bool want_first = false;
  long cells = 0;
  double lift_vx = 0.0;
  std::size_t first = npos_cell;
};

// Primitives of the n cells from storage index c into w, from conserved rows u (u[q][0 .. n-1]);
// returns how many of them are active (mk[i] > 0) and inadmissible. With Clip, active cells with
// -inf < p < p_min get p = p_min first (physics.md 6.3; branchless) and `clipped` says whether
// any did.
template <bool Clip, class A>
long primitives_row(std::array<const double*, 5> u, A mk, Fields& w, Index c, int n, double g,
                    double pinf, double p_min = 0.0, bool* clipped = nullptr) {
  std::array<double*, 5> out;
  for (int q = 0; q < 5; ++q) out[q] = w[q].data() + c;
  long bad = 0;
  [[maybe_unused]] simd::vmask any_v{};
  [[maybe_unused]] bool any_s = false;
  auto cells = [&]<class T>(int i) {
    std::array<T, 5> cu, cw;
    for (int q = 0; q < 5; ++q) cu[q] = ld<T>(u[q] + i);
    primitive_of<T>(cu, g, pinf, cw);
    const auto active = flag<T>(mk, i) > 0.0;
    if constexpr (Clip) {
      const auto lo = clip_mask(cw[4], p_min, active);
      cw[4] = simd::select_(lo, T{} + p_min, cw[4]);
      if constexpr (std::is_same_v<T, double>)
        any_s = any_s || lo;
      else
        any_v = any_v | lo;
    }
    const auto ok = admissible_of<T>(cw, pinf);
    for (int q = 0; q < 5; ++q) st<T>(out[q] + i, cw[q]);
    bad += simd::count_(simd::and_(simd::not_(ok), active));
  };
  int i = 0;
  for (; i + simd::lanes <= n; i += simd::lanes) cells.template operator()<simd::vd>(i);
  for (; i < n; ++i) cells.template operator()<double>(i);
  if constexpr (Clip) *clipped = any_s || simd::bits_(any_v) != 0;
  return bad;
}

// The accounting of n cells (from storage index c, conserved rows u) that primitives_row<true>
// clipped: the lift p_min - p of each into lift[0 .. n-1] (0 where not clipped), the count, the
// sum of lift x vx (vx aligned with u) and a clipped cell into `clip`. Runs only for runs of
// cells with a clip.
template <class A>
void tally_row(std::array<const double*, 5> u, A mk, const double* vx, Index c, int n, double g,
               double pinf, RowClip& clip, double* lift) {
  long cells = 0;
  simd::vd lift_vx{};
  double lift_vx_tail = 0.0;
  auto tally = [&]<class T>(int i) {
    std::array<T, 5> cu, cw;
    for (int q = 0; q < 5; ++q) cu[q] = ld<T>(u[q] + i);
    primitive_of<T>(cu, g, pinf, cw);
    const PressureClip<T> pc = clip_pressure(cw[4], clip.p_min, flag<T>(mk, i) > 0.0);
    st<T>(lift + i, pc.lift);
    cells += simd::count_(pc.lift > 0.0);
    if constexpr (std::is_same_v<T, double>)
      lift_vx_tail += pc.lift * vx[i];
    else
      lift_vx += pc.lift * ld<T>(vx + i);
  };
  int i = 0;
  for (; i + simd::lanes <= n; i += simd::lanes) tally.template operator()<simd::vd>(i);
  for (; i < n; ++i) tally.template operator()<double>(i);
  for (int k = 0; k < simd::lanes; ++k) lift_vx_tail += lift_vx[k];
  clip.cells += cells;
  clip.lift_vx += lift_vx_tail;
  if (clip.want_first && clip.first == npos_cell)
    for (int k = 0; k < n; ++k)
      if (lift[k] > 0.0) {
        clip.first = std::size_t(c + k);
        break;
      }
}

// One conserved component of the new stage state from U0, the stored stage, the accumulator
// and the masked residual rr (see StageKind).
template <StageKind K>
inline double stage_value(double& u0, double* st, double* acc, double rr, double a, double b,
                          double d, double e) {
  if constexpr (K == StageKind::rk4_first) {
    *acc = u0 + e * rr;
    return u0 + d * rr;
  } else if constexpr (K == StageKind::rk4_mid) {
    *acc += e * rr;
    return u0 + d * rr;
  } else if constexpr (K == StageKind::rk4_last) {
    return u0 = *acc + d * rr;
  } else if constexpr (K == StageKind::ssp_first) {
    return *st = u0 + d * rr;
  } else if constexpr (K == StageKind::ssp_stage) {
    return *st = a * u0 + b * *st + d * rr;
  } else {
    return u0 = a * u0 + b * *st + d * rr;
  }
}

// The stage update of one row of nx cells starting at storage index c (r: residual row), fused
// with the primitives of the new stage state into `w`; returns the number of inadmissible
// active cells. With Clip, the cut-off clips the new stage state (physics.md 6.3): the
// primitives, and the total energy of a stored state (U0 after the last stage, the SSP stage);
// vx: the x volume factors of the row's cells.
template <StageKind K, bool Clip, class A>
long update_row_t(const StageUpdate& up, Index c, int nx, const FieldRows& r, A act, Fields& w,
                  double g, double pinf, RowClip* clip, const double* vx) {
  const double a = up.a, b = up.b, d = up.d, e = up.e;
  const bool has_st = !up.stage->at(0).empty(), has_acc = !up.acc->at(0).empty();
  constexpr int chunk = 256;
  double buf[5][chunk];
  long bad = 0;
  for (int i0 = 0; i0 < nx; i0 += chunk) {
    const int m = std::min(chunk, nx - i0);
    const Index c0 = c + i0;
    const auto mk = shift(act, c0);
    // One component at a time (few memory streams), the new stage state into a row buffer.
    for (int q = 0; q < 5; ++q) {
      double* __restrict u0 = up.u0->at(q).data() + c0;
      double* __restrict st = has_st ? up.stage->at(q).data() + c0 : nullptr;
      double* __restrict acc = has_acc ? up.acc->at(q).data() + c0 : nullptr;
      const double* __restrict rq = r[q] + i0;
      double* __restrict out = buf[q];
#pragma omp simd
      for (int i = 0; i < m; ++i)
        out[i] = stage_value<K>(u0[i], st + i, acc + i, flag<double>(mk, i) * rq[i], a, b, d, e);
    }
    const std::array<const double*, 5> rows{buf[0], buf[1], buf[2], buf[3], buf[4]};
    if constexpr (Clip) {
      bool clipped = false;
      bad += primitives_row<true>(rows, mk, w, c0, m, g, pinf, clip->p_min, &clipped);
      if (clipped) {
        double lift[chunk];
        tally_row(rows, mk, vx + i0, c0, m, g, pinf, *clip, lift);
        // The stored state's total energy rises by lift / (gamma - 1) (RK4's intermediate
        // states are not stored: their clip acts through the primitives of the next residual).
        if constexpr (K != StageKind::rk4_first && K != StageKind::rk4_mid) {
          constexpr bool to_stage = K == StageKind::ssp_first || K == StageKind::ssp_stage;
          double* __restrict energy = (to_stage ? up.stage : up.u0)->at(4).data() + c0;
          for (int i = 0; i < m; ++i) energy[i] += lift[i] / (g - 1.0);
        }
      }
    } else {
      bad += primitives_row<false>(rows, mk, w, c0, m, g, pinf);
    }
  }
  return bad;
}

template <bool Clip, class A>
long update_row(const StageUpdate& up, Index c, int nx, const FieldRows& r, A act, Fields& w,
                double g, double pinf, RowClip* clip = nullptr, const double* vx = nullptr) {
  switch (up.kind) {
  case StageKind::rk4_first:
    return update_row_t<StageKind::rk4_first, Clip, A>(up, c, nx, r, act, w, g, pinf, clip, vx);
  case StageKind::rk4_mid:
    return update_row_t<StageKind::rk4_mid, Clip, A>(up, c, nx, r, act, w, g, pinf, clip, vx);
  case StageKind::rk4_last:
    return update_row_t<StageKind::rk4_last, Clip, A>(up, c, nx, r, act, w, g, pinf, clip, vx);
  case StageKind::ssp_first:
    return update_row_t<StageKind::ssp_first, Clip, A>(up, c, nx, r, act, w, g, pinf, clip, vx);
  case StageKind::ssp_stage:
    return update_row_t<StageKind::ssp_stage, Clip, A>(up, c, nx, r, act, w, g, pinf, clip, vx);
  case StageKind::ssp_last:
    return update_row_t<StageKind::ssp_last, Clip, A>(up, c, nx, r, act, w, g, pinf, clip, vx);
  }
  return 0;
}

// y-rows per column of a 3D sweep. The kernels run over a slab's rows at once; measured on
// 128^3: spans of about 8192 cells amortize their start-up best with MUSCL (16 rows of 128 cells
// cost 2-4 % more per cell), while MP5, whose wider stencil reads more planes, is best at about
// 2048. As many columns as threads, or a multiple of them.
int column_rows(int ny, int pitch, bool parallel, Limiter limiter) {
  const int threads = parallel ? std::max(1, omp_get_max_threads()) : 1;
  const int rows = std::max(1, (limiter == Limiter::mp5 ? 2048 : 8192) / pitch);
  int columns = (ny + rows - 1) / rows;
  if (columns < 4 * threads) columns = std::max(threads, columns / threads * threads);
  columns = std::min(columns, ny);
  return (ny + columns - 1) / columns;
}

} // namespace

FvOperator::FvOperator(const Grid& grid, const StiffenedGas& eos, const SchemeOptions& scheme,
                       const SideConditions& sides, const Primitive& ambient,
                       const CavitationOptions& cavitation)
    : grid_(grid), eos_(eos), scheme_(scheme), sides_(sides),
      ambient_(ambient), w_{make_fields(grid.storage_cells()), make_fields(grid.storage_cells())},
      act_(grid.storage_cells(), 1.0), cutoff_(cavitation.model == CavitationModel::cutoff),
      p_min_(cavitation.p_min), p_face_lo_(face_pressure_floor(cavitation, eos)) {
  const auto n = grid.cells_per_axis();
  const int dims = grid.dimensions();
  outer_ = dims == 1 ? -1 : dims - 1;
  slabs_ = dims == 1 ? 1 : n[dims - 1];
  if (dims == 3) {
    block_rows_ = column_rows(n[1], int(grid.strides()[1]), grid.parallel(), scheme.limiter);
    columns_ = (n[1] + block_rows_ - 1) / block_rows_;
  }
  block_all_active_.assign(std::size_t(columns_) * std::size_t(slabs_), 1);
  for (Fields& w : w_) {
    std::fill(w[0].begin(), w[0].end(), ambient.rho);
    std::fill(w[4].begin(), w[4].end(), ambient.p);
  }
  ensure_workspaces();
}

void FvOperator::ensure_workspaces() {
  const std::size_t threads = std::size_t(std::max(1, omp_get_max_threads()));
  if (thread_clips_.size() < threads) thread_clips_.resize(threads);
  if (workspaces_.size() >= threads) return;
  workspaces_.resize(threads);
  // For the largest slab (see slab_range).
  const std::size_t doubles = SlabShape(grid_, 0, block_rows_).workspace_doubles();
  for (auto& ws : workspaces_) ws.data.assign(doubles, 0.0);
}

void FvOperator::set_active(std::span<const std::uint8_t> active) {
  for (std::size_t c = 0; c < act_.size(); ++c) act_[c] = active[c] ? 1.0 : 0.0;
  // Storage rows along x (in 3D per (y, z), in 2D per y; one in 1D) with no inactive cell. A
  // slab's stencils reach at most 3 rows either way along y and z (MP5).
  const auto ext = grid_.storage_extent();
  const int dims = grid_.dimensions();
  const int ey = dims >= 2 ? ext[1] : 1, ez = dims == 3 ? ext[2] : 1;
  const std::size_t row_cells = std::size_t(ext[0]);
  std::vector<std::uint8_t> row_full(std::size_t(ey) * std::size_t(ez), 1);
  for (std::size_t c = 0; c < act_.size(); ++c)
    if (!active[c]) row_full[c / row_cells] = 0;
  const auto g = grid_.ghosts();
  auto rows_full = [&](int j_lo, int j_hi, int k_lo, int k_hi) { // storage rows, inclusive
    for (int k = std::max(0, k_lo); k <= std::min(ez - 1, k_hi); ++k)
      for (int j = std::max(0, j_lo); j <= std::min(ey - 1, j_hi); ++j)
        if (!row_full[std::size_t(k) * std::size_t(ey) + std::size_t(j)]) return false;
    return true;
  };
  for (int col = 0; col < columns_; ++col)
    for (int s = 0; s < slabs_; ++s) {
      bool full = true;
      if (dims == 3) { // rows j0 - 3 .. j0 + rows + 2 (the y faces), planes s - 3 .. s + 3
        const int j0 = g[1] + col * block_rows_, k0 = g[2] + s;
        full = rows_full(j0 - 3, j0 + block_rows_ + 2, k0 - 3, k0 + 3);
      } else if (dims == 2) {
        full = rows_full(g[1] + s - 3, g[1] + s + 3, 0, 0);
      } else {
        full = rows_full(0, 0, 0, 0);
      }
      block_all_active_[std::size_t(col) * std::size_t(slabs_) + std::size_t(s)] = full;
    }
}

std::size_t FvOperator::fast_blocks() const {
  return std::size_t(std::count(block_all_active_.begin(), block_all_active_.end(), 1));
}

std::size_t FvOperator::prepare(const Fields& u) {
  const IndexBox box = grid_.interior();
  const Index sy = grid_.strides()[1], sz = grid_.strides()[2];
  long bad = 0;
#pragma omp parallel for if (grid_.parallel()) collapse(2) schedule(static) reduction(+ : bad)
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j) {
      const Index c = box.lo[0] + sy * j + sz * k;
      bad += primitives_row<false>(
          {u[0].data() + c, u[1].data() + c, u[2].data() + c, u[3].data() + c, u[4].data() + c},
          act_.data() + c, w_[cur_], c, box.hi[0] - box.lo[0], eos_.gamma, eos_.p_inf);
    }
  return finish(bad);
}

std::size_t FvOperator::finish(long bad) {
  // design.md 6: the neighbours' layers travel while the physical sides' ghosts are filled (they
  // neither read the cut sides' ghosts nor write the layers sent).
  if (halo_) halo_->start(grid_, w_[cur_]);
  fill_ghosts(grid_, sides_, ambient_, eos_, w_[cur_], far_field_,
              halo_ ? halo_->shared_sides() : SharedSides{}, &far_field_states_);
  if (halo_) halo_->finish(grid_, w_[cur_]);
  if (bad == 0) return npos_cell;
  // Report the first offending cell (serial, only on failure).
  const IndexBox box = grid_.interior();
  const double pinf = eos_.p_inf;
  const Fields& w = w_[cur_];
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j)
      for (int i = box.lo[0]; i < box.hi[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        const double p = w[4][c];
        const bool ok = std::isfinite(w[0][c]) && w[0][c] > 0.0 && std::isfinite(p) &&
                        p + pinf > 0.0 && std::isfinite(w[1][c]) && std::isfinite(w[2][c]) &&
                        std::isfinite(w[3][c]);
        if (!ok && act_[c] > 0.0) return c;
      }
  return npos_cell;
}

// Calls run.template operator()<L>() with the compile-time limiter L named by `limiter`.
template <class Run>
void with_limiter(Limiter limiter, Run&& run) {
  switch (limiter) {
  case Limiter::none:
    return run.template operator()<Limiter::none>();
  case Limiter::minmod:
    return run.template operator()<Limiter::minmod>();
  case Limiter::van_leer:
    return run.template operator()<Limiter::van_leer>();
  case Limiter::mc:
    return run.template operator()<Limiter::mc>();
  case Limiter::superbee:
    return run.template operator()<Limiter::superbee>();
  case Limiter::mp5:
    return run.template operator()<Limiter::mp5>();
  }
}

void FvOperator::face_fluxes(std::size_t c0, std::ptrdiff_t off, int n, int axis,
                             std::array<double*, 5> f, const SlopeRows* slopes, bool masked) const {
  with_limiter(scheme_.limiter, [&]<Limiter L>() {
    const Index c = Index(c0);
    if (masked)
      dispatch_flux<L>(scheme_.flux, w_[cur_], act_.data(), c, off, n, axis, eos_, p_face_lo_, f,
                       slopes);
    else
      dispatch_flux<L>(scheme_.flux, w_[cur_], AllActive{}, c, off, n, axis, eos_, p_face_lo_, f,
                       slopes);
  });
}

void FvOperator::slopes_along(std::size_t c0, std::ptrdiff_t stride, int n,
                              std::array<double*, 5> out) const {
  with_limiter(scheme_.limiter, [&]<Limiter L>() {
    if constexpr (L != Limiter::none && L != Limiter::mp5)
      cell_slopes<L>(w_[cur_], Index(c0), stride, n, out);
  });
}

template <class Sink>
void FvOperator::slab_range(int s_begin, int s_end, int j0, int rows, Workspace& buffer,
                            Sink& sink) {
  const SlabShape slab(grid_, j0, rows);
  SlabWorkspace ws(buffer.data, slab);
  const auto g = slab.ghosts;
  const auto st = slab.strides;
  const int nx = slab.nx, dims = slab.dims, span = slab.span;
  const Index pitch = slab.pitch;
  const bool muscl = scheme_.limiter != Limiter::none && scheme_.limiter != Limiter::mp5;
  const bool axisym = grid_.geometry() == Geometry::axisymmetric;
  const double* xlo = grid_.lo_weights(0).data() + g[0];
  const double* xhi = grid_.hi_weights(0).data() + g[0];
  const double* ylo = dims == 3 ? grid_.lo_weights(1).data() + g[1] + j0 : nullptr;
  const double* yhi = dims == 3 ? grid_.hi_weights(1).data() + g[1] + j0 : nullptr;
  // Slopes along the outer axis of the cells of slab s.
  auto outer_slopes = [&](int s, const FieldRows& out) {
    if (muscl) slopes_along(std::size_t(slab.row_start(s, 0)), st[outer_], span, out);
  };
  // The faces between slabs s - 1 and s, from the outer slopes of their cells.
  // Whether the stencils of slab s (its faces and the outer faces on either side) meet an
  // inactive cell.
  const std::uint8_t* all_active =
      block_all_active_.data() + std::size_t(j0 / block_rows_) * std::size_t(slabs_);
  auto masked_at = [&](int s) { return !fast_path_ || !all_active[s]; };
  auto outer_faces = [&](int s, const FieldRows& f, const FieldRows& below, const FieldRows& above,
                         bool masked) {
    const SlopeRows sl = slope_rows(below, above);
    face_fluxes(std::size_t(slab.row_start(s, 0)), st[outer_], span, outer_, f,
                muscl ? &sl : nullptr, masked);
  };
  if (outer_ >= 0) {
    outer_slopes(s_begin - 1, ws.outer_slope_lo);
    outer_slopes(s_begin, ws.outer_slope_hi);
    outer_faces(s_begin, ws.outer_flux_lo, ws.outer_slope_lo, ws.outer_slope_hi,
                masked_at(s_begin));
  }
  for (int s = s_begin; s < s_end; ++s) {
    const Index c0 = slab.row_start(s, 0);
    const bool masked = masked_at(s);
    if (muscl) slopes_along(std::size_t(c0 - 1), 1, span + 2, ws.x_slope);
    const SlopeRows xs = slope_rows(ws.x_slope, shifted(ws.x_slope, 1)); // cells m - 1 and m
    face_fluxes(std::size_t(c0), 1, span + 1, 0, ws.x_flux, muscl ? &xs : nullptr, masked);
    if (dims == 3) {
      if (muscl) slopes_along(std::size_t(c0 - pitch), st[1], int(slab.y_span + pitch), ws.y_slope);
      const SlopeRows ys = slope_rows(ws.y_slope, shifted(ws.y_slope, pitch)); // below c0 + m
      face_fluxes(std::size_t(c0), st[1], int(slab.y_span), 1, ws.y_flux, muscl ? &ys : nullptr,
                  masked);
    }
    // Outer faces (y in 2D, z in 3D): the upper face plane becomes the next slab's lower one.
    if (outer_ >= 0) {
      outer_slopes(s + 1, ws.outer_slope_lo); // the next slab's, over the previous one's
      outer_faces(s + 1, ws.outer_flux_hi, ws.outer_slope_hi, ws.outer_slope_lo, masked);
    }
    double wl = 0.0, wh = 0.0;
    if (outer_ >= 0) {
      wl = grid_.lo_weights(outer_)[std::size_t(g[outer_] + s)];
      wh = grid_.hi_weights(outer_)[std::size_t(g[outer_] + s)];
    }
    // Row by row: the residual of a row from its faces, then the stage update of the row.
    const FieldRows& rs = ws.residual;
    for (int r = 0; r < rows; ++r) {
      const Index c = slab.row_start(s, r), o = r * pitch;
      const FaceRows outer_rows{shifted(ws.outer_flux_lo, o), shifted(ws.outer_flux_hi, o), wl, wh};
      if (dims == 3) {
        const FaceRows y_rows{shifted(ws.y_flux, o), shifted(ws.y_flux, o + pitch), ylo[r], yhi[r]};
        row_residual<2>(rs, shifted(ws.x_flux, o), xlo, xhi, {y_rows, outer_rows}, nx);
      } else if (dims == 2) {
        row_residual<1>(rs, shifted(ws.x_flux, o), xlo, xhi, {outer_rows}, nx);
      } else {
        row_residual<0>(rs, shifted(ws.x_flux, o), xlo, xhi, {}, nx);
      }
      // Axisymmetric source: +p dx dr in the radial momentum, i.e. p / r per volume.
      if (axisym) {
        const double wsrc = grid_.source_weights()[std::size_t(g[1] + s)];
        const double* __restrict p = w_[cur_][4].data() + c;
        double* __restrict out = rs[2];
#pragma omp simd
        for (int i = 0; i < nx; ++i) out[i] += wsrc * p[i];
      }
      sink(c, nx, rs, masked);
    }
    if (outer_ >= 0) {
      std::swap(ws.outer_flux_lo, ws.outer_flux_hi);
      std::swap(ws.outer_slope_lo, ws.outer_slope_hi);
    }
  }
}

template <class Sink>
void FvOperator::sweep(Sink&& sink) {
  ensure_workspaces();
  const int slabs = slabs_;
  if (grid_.dimensions() == 3) {
    // 3D: columns of block_rows_ y-rows, each swept along z with its own rolling z faces, so that
    // the stencil planes of a column stay in cache.
    const int ny = grid_.cells_per_axis()[1];
    const int columns = (ny + block_rows_ - 1) / block_rows_;
#pragma omp parallel for if (grid_.parallel()) schedule(static)
    for (int col = 0; col < columns; ++col) {
      const int j0 = col * block_rows_, rows = std::min(block_rows_, ny - j0);
      slab_range(0, slabs, j0, rows, workspaces_[std::size_t(omp_get_thread_num())], sink);
    }
    return;
  }
#pragma omp parallel if (grid_.parallel())
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int s0 = int(std::int64_t(slabs) * t / nt), s1 = int(std::int64_t(slabs) * (t + 1) / nt);
    if (s1 > s0) slab_range(s0, s1, 0, 1, workspaces_[std::size_t(t)], sink);
  }
}

void FvOperator::residual(Fields& r) {
  const double* act = act_.data();
  auto store = [&](Index c, int nx, const FieldRows& rr, bool) {
    for (int q = 0; q < 5; ++q)
      for (int i = 0; i < nx; ++i) r[q][std::size_t(c + i)] = act[c + i] * rr[q][i];
  };
  sweep(store);
}

void FvOperator::reset_clips() {
  ensure_workspaces();
  for (ThreadClip& t : thread_clips_) t.clip = {};
}

void FvOperator::reduce_clips() {
  clip_ = {};
  for (const ThreadClip& t : thread_clips_) {
    clip_.cells += t.clip.cells;
    clip_.lift_volume += t.clip.lift_volume;
    clip_.first_cell = std::min(clip_.first_cell, t.clip.first_cell);
  }
}

// Folds a row's cut-off counts (row from storage index c) into the calling thread's tally: the
// row's sum of lift x vx times the y and z volume factors of the row.
void FvOperator::add_row_clip(std::size_t c, long cells, double lift_vx, std::size_t first) {
  const auto ijk = grid_.coordinates(c);
  StageClip& t = thread_clips_[std::size_t(omp_get_thread_num())].clip;
  t.cells += cells;
  t.lift_volume += lift_vx * grid_.volume_factors(1)[std::size_t(ijk[1])] *
                   grid_.volume_factors(2)[std::size_t(ijk[2])];
  t.first_cell = std::min(t.first_cell, first);
}

namespace {
// Adds the terms of the cells c .. c + nx - 1 (terms sorted by cell) to the row's residual rr.
void add_row_terms(std::span<const CellTerm> terms, Index c, int nx, const FieldRows& rr) {
  auto t = std::lower_bound(terms.begin(), terms.end(), std::size_t(c),
                            [](const CellTerm& a, std::size_t cell) { return a.cell < cell; });
  for (; t != terms.end() && t->cell < std::size_t(c + nx); ++t) {
    const std::size_t i = t->cell - std::size_t(c);
    rr[0][i] += t->dudt.rho;
    rr[1][i] += t->dudt.mx;
    rr[2][i] += t->dudt.my;
    rr[3][i] += t->dudt.mz;
    rr[4][i] += t->dudt.E;
  }
}
} // namespace

std::size_t FvOperator::residual_and_update(const StageUpdate& up,
                                            std::span<const CellTerm> terms) {
  const double* act = act_.data();
  Fields& next = w_[1 - cur_];
  std::atomic<long> bad{0};
  if (cutoff_) {
    reset_clips();
    const double* vx = grid_.volume_factors(0).data() + grid_.ghosts()[0];
    auto apply = [&](Index c, int nx, const FieldRows& rr, bool masked) {
      if (!terms.empty()) add_row_terms(terms, c, nx, rr);
      RowClip rc{p_min_, find_first_};
      const double g = eos_.gamma, pinf = eos_.p_inf;
      const long b = masked ? update_row<true>(up, c, nx, rr, act, next, g, pinf, &rc, vx)
                            : update_row<true>(up, c, nx, rr, AllActive{}, next, g, pinf, &rc, vx);
      if (rc.cells) add_row_clip(std::size_t(c), rc.cells, rc.lift_vx, rc.first);
      if (b) bad += b;
    };
    sweep(apply);
    reduce_clips();
  } else {
    auto apply = [&](Index c, int nx, const FieldRows& rr, bool masked) {
      if (!terms.empty()) add_row_terms(terms, c, nx, rr);
      const double g = eos_.gamma, pinf = eos_.p_inf;
      const long b = masked ? update_row<false>(up, c, nx, rr, act, next, g, pinf)
                            : update_row<false>(up, c, nx, rr, AllActive{}, next, g, pinf);
      if (b) bad += b;
    };
    sweep(apply);
  }
  cur_ = 1 - cur_;
  return finish(bad);
}

} // namespace shockfrac::fluid
