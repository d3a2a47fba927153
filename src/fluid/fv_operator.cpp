// Finite-volume residual: vectorized face kernels (MUSCL + flux in the face frame) and the fused
// slab sweep with the Runge-Kutta stage update.
#include "fluid/fv_operator.hpp"

#include "fluid/flux.hpp"
#include "fluid/reconstruction.hpp"

#include <algorithm>
#include <limits>
#include <omp.h>

namespace shockfrac::fluid {
namespace {

using Index = std::ptrdiff_t;

// Fluxes through n faces along `axis`; face m lies between cells c0 + m - off and c0 + m. The
// velocity is rotated into the face frame by choosing the normal and tangential components.
template <Limiter L, FluxScheme S>
void face_kernel(const Fields& w, const double* __restrict act, Index c0, Index off, int n, int axis,
                 const StiffenedGas eos, std::array<double*, 5> f) {
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  const double* __restrict rho = w[0].data();
  const double* __restrict un = w[1 + axis].data();
  const double* __restrict ut1 = w[1 + a1].data();
  const double* __restrict ut2 = w[1 + a2].data();
  const double* __restrict pr = w[4].data();
  double* __restrict f0 = f[0];
  double* __restrict fn = f[1 + axis];
  double* __restrict f1 = f[1 + a1];
  double* __restrict f2 = f[1 + a2];
  double* __restrict f4 = f[4];
  const double pinf = eos.p_inf;
#pragma omp simd
  for (int m = 0; m < n; ++m) {
    const Index c = c0 + m, cm = c - off, cmm = c - 2 * off, cp = c + off;
    Primitive l{rho[cm], un[cm], ut1[cm], ut2[cm], pr[cm]};
    Primitive r{rho[c], un[c], ut1[c], ut2[c], pr[c]};
    if constexpr (L != Limiter::none) {
      const double ml = 0.5 * act[cmm] * act[c], mr = 0.5 * act[cm] * act[cp];
      auto left = [&](const double* q) {
        return q[cm] + ml * limited_slope<L>(q[cm] - q[cmm], q[c] - q[cm]);
      };
      auto right = [&](const double* q) {
        return q[c] - mr * limited_slope<L>(q[c] - q[cm], q[cp] - q[c]);
      };
      const Primitive lr{left(rho), left(un), left(ut1), left(ut2), left(pr)};
      const Primitive rr{right(rho), right(un), right(ut1), right(ut2), right(pr)};
      // Keep the reconstruction only where it stays admissible (else first order).
      const bool okl = lr.rho > 0.0 && lr.p + pinf > 0.0;
      const bool okr = rr.rho > 0.0 && rr.p + pinf > 0.0;
      l = okl ? lr : l;
      r = okr ? rr : r;
    }
    Conserved flux;
    if constexpr (S == FluxScheme::hllc) {
      flux = hllc_flux(l, r, eos);
    } else if constexpr (S == FluxScheme::exact) {
      flux = exact_flux(l, r, eos);
    } else {
      flux = roe_flux(l, r, eos);
    }
    const double mask = act[cm] * act[c];
    f0[m] = mask * flux.rho;
    fn[m] = mask * flux.mx;
    f1[m] = mask * flux.my;
    f2[m] = mask * flux.mz;
    f4[m] = mask * flux.E;
  }
}

template <Limiter L>
void dispatch_flux(FluxScheme s, const Fields& w, const double* act, Index c0, Index off, int n,
                   int axis, const StiffenedGas& eos, std::array<double*, 5> f) {
  switch (s) {
  case FluxScheme::hllc: face_kernel<L, FluxScheme::hllc>(w, act, c0, off, n, axis, eos, f); break;
  case FluxScheme::exact: face_kernel<L, FluxScheme::exact>(w, act, c0, off, n, axis, eos, f); break;
  case FluxScheme::roe: face_kernel<L, FluxScheme::roe>(w, act, c0, off, n, axis, eos, f); break;
  }
}

// The stage update of one row of nx cells starting at storage index c; r: residual row.
void update_row(const StageUpdate& up, Index c, int nx, std::array<const double*, 5> r,
                const double* __restrict act) {
  for (int q = 0; q < 5; ++q) {
    const double* __restrict rq = r[q];
    double* __restrict u0 = up.u0->at(q).data() + c;
    double* __restrict st = up.stage ? up.stage->at(q).data() + c : nullptr;
    double* __restrict acc = up.acc ? up.acc->at(q).data() + c : nullptr;
    const double* __restrict m = act + c;
    const double a = up.a, b = up.b, d = up.d, e = up.e;
    switch (up.kind) {
    case StageKind::rk4_first:
#pragma omp simd
      for (int i = 0; i < nx; ++i) {
        const double rr = m[i] * rq[i];
        acc[i] = u0[i] + e * rr;
        st[i] = u0[i] + d * rr;
      }
      break;
    case StageKind::rk4_mid:
#pragma omp simd
      for (int i = 0; i < nx; ++i) {
        const double rr = m[i] * rq[i];
        acc[i] += e * rr;
        st[i] = u0[i] + d * rr;
      }
      break;
    case StageKind::rk4_last:
#pragma omp simd
      for (int i = 0; i < nx; ++i) u0[i] = acc[i] + d * m[i] * rq[i];
      break;
    case StageKind::ssp_first:
#pragma omp simd
      for (int i = 0; i < nx; ++i) st[i] = u0[i] + d * m[i] * rq[i];
      break;
    case StageKind::ssp_stage:
#pragma omp simd
      for (int i = 0; i < nx; ++i) st[i] = a * u0[i] + b * st[i] + d * m[i] * rq[i];
      break;
    case StageKind::ssp_last:
#pragma omp simd
      for (int i = 0; i < nx; ++i) u0[i] = a * u0[i] + b * st[i] + d * m[i] * rq[i];
      break;
    }
  }
}

} // namespace

FvOperator::FvOperator(const Grid& grid, const StiffenedGas& eos, const SchemeOptions& scheme,
                       const SideConditions& sides, const Primitive& ambient)
    : grid_(grid), eos_(eos), scheme_(scheme), sides_(sides), ambient_(ambient),
      w_(make_fields(grid.storage_cells())), act_(grid.storage_cells(), 1.0) {
  const auto n = grid.cells_per_axis();
  const int dims = grid.dimensions();
  outer_ = dims == 1 ? -1 : dims - 1;
  slabs_ = dims == 1 ? 1 : n[dims - 1];
  rows_ = dims == 3 ? n[1] : 1;
  slab_cells_ = std::size_t(n[0]) * std::size_t(rows_);
  for (int q = 0; q < 5; ++q) std::fill(w_[q].begin(), w_[q].end(), 0.0);
  std::fill(w_[0].begin(), w_[0].end(), ambient.rho);
  std::fill(w_[4].begin(), w_[4].end(), ambient.p);
  ensure_workspaces();
}

void FvOperator::ensure_workspaces() {
  const std::size_t threads = std::size_t(std::max(1, omp_get_max_threads()));
  if (workspaces_.size() >= threads) return;
  const std::size_t nx = std::size_t(grid_.cells_per_axis()[0]);
  workspaces_.resize(threads);
  for (auto& ws : workspaces_) ws.data.assign(5 * (3 * slab_cells_ + 2 * nx + 1), 0.0);
}

void FvOperator::set_active(std::span<const std::uint8_t> active) {
  for (std::size_t c = 0; c < act_.size(); ++c) act_[c] = active[c] ? 1.0 : 0.0;
}

std::size_t FvOperator::prepare(const Fields& u) {
  const IndexBox box = grid_.interior();
  const double g = eos_.gamma, gm1 = g - 1.0, pinf = eos_.p_inf;
  const double inf = std::numeric_limits<double>::infinity();
  const Index sy = grid_.strides()[1], sz = grid_.strides()[2];
  long bad = 0;
#pragma omp parallel for collapse(2) schedule(static) reduction(+ : bad)
  for (int k = box.lo[2]; k < box.hi[2]; ++k) {
    for (int j = box.lo[1]; j < box.hi[1]; ++j) {
      const Index c0 = box.lo[0] + sy * j + sz * k;
      const int nx = box.hi[0] - box.lo[0];
      const double* __restrict r = u[0].data() + c0;
      const double* __restrict mx = u[1].data() + c0;
      const double* __restrict my = u[2].data() + c0;
      const double* __restrict mz = u[3].data() + c0;
      const double* __restrict e = u[4].data() + c0;
      double* __restrict wr = w_[0].data() + c0;
      double* __restrict wu = w_[1].data() + c0;
      double* __restrict wv = w_[2].data() + c0;
      double* __restrict ww = w_[3].data() + c0;
      double* __restrict wp = w_[4].data() + c0;
      const double* __restrict m = act_.data() + c0;
      long row_bad = 0;
#pragma omp simd reduction(+ : row_bad)
      for (int i = 0; i < nx; ++i) {
        const double inv = 1.0 / r[i];
        const double uu = mx[i] * inv, vv = my[i] * inv, wv_ = mz[i] * inv;
        const double p = gm1 * (e[i] - 0.5 * (mx[i] * uu + my[i] * vv + mz[i] * wv_)) - g * pinf;
        wr[i] = r[i];
        wu[i] = uu;
        wv[i] = vv;
        ww[i] = wv_;
        wp[i] = p;
        const bool ok = r[i] > 0.0 && r[i] < inf && p + pinf > 0.0 && p < inf &&
                        std::abs(uu) + std::abs(vv) + std::abs(wv_) < inf;
        row_bad += (!ok && m[i] > 0.0) ? 1 : 0;
      }
      bad += row_bad;
    }
  }
  fill_ghosts(grid_, sides_, ambient_, eos_, w_);
  if (bad == 0) return npos_cell;
  // Report the first offending cell (serial, only on failure).
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j)
      for (int i = box.lo[0]; i < box.hi[0]; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        const double p = w_[4][c];
        const bool ok = std::isfinite(w_[0][c]) && w_[0][c] > 0.0 && std::isfinite(p) &&
                        p + pinf > 0.0 && std::isfinite(w_[1][c]) && std::isfinite(w_[2][c]) &&
                        std::isfinite(w_[3][c]);
        if (!ok && act_[c] > 0.0) return c;
      }
  return npos_cell;
}

void FvOperator::face_fluxes(std::size_t c0, std::ptrdiff_t off, int n, int axis,
                             std::array<double*, 5> f) const {
  const Index c = Index(c0);
  switch (scheme_.limiter) {
  case Limiter::none: dispatch_flux<Limiter::none>(scheme_.flux, w_, act_.data(), c, off, n, axis, eos_, f); break;
  case Limiter::minmod: dispatch_flux<Limiter::minmod>(scheme_.flux, w_, act_.data(), c, off, n, axis, eos_, f); break;
  case Limiter::van_leer: dispatch_flux<Limiter::van_leer>(scheme_.flux, w_, act_.data(), c, off, n, axis, eos_, f); break;
  case Limiter::mc: dispatch_flux<Limiter::mc>(scheme_.flux, w_, act_.data(), c, off, n, axis, eos_, f); break;
  }
}

template <class Sink>
void FvOperator::slab_range(int s_begin, int s_end, Workspace& ws, Sink& sink) {
  const auto n = grid_.cells_per_axis();
  const auto g = grid_.ghosts();
  const auto st = grid_.strides();
  const int nx = n[0], dims = grid_.dimensions();
  const std::size_t sc = slab_cells_;
  double* base = ws.data.data();
  std::array<double*, 5> rs, frow, fy, flo, fhi;
  for (int q = 0; q < 5; ++q) {
    rs[q] = base + q * sc;
    flo[q] = base + 5 * sc + q * sc;
    fhi[q] = base + 10 * sc + q * sc;
    frow[q] = base + 15 * sc + std::size_t(q) * (nx + 1);
    fy[q] = base + 15 * sc + 5 * std::size_t(nx + 1) + std::size_t(q) * nx;
  }
  const double* xlo = grid_.lo_weights(0).data() + g[0];
  const double* xhi = grid_.hi_weights(0).data() + g[0];
  const bool axisym = grid_.geometry() == Geometry::axisymmetric;
  // Storage index of the first interior cell of row `r` of slab `s` (s may be one past the end).
  auto row_start = [&](int s, int r) -> Index {
    if (dims == 1) return Index(g[0]);
    if (dims == 2) return g[0] + st[1] * (g[1] + s);
    return g[0] + st[1] * (g[1] + r) + st[2] * (g[2] + s);
  };
  auto outer_faces = [&](int s, std::array<double*, 5> f) {
    for (int r = 0; r < rows_; ++r) {
      std::array<double*, 5> fr;
      for (int q = 0; q < 5; ++q) fr[q] = f[q] + std::size_t(r) * nx;
      face_fluxes(std::size_t(row_start(s, r)), st[outer_], nx, outer_, fr);
    }
  };
  if (outer_ >= 0) outer_faces(s_begin, flo);
  for (int s = s_begin; s < s_end; ++s) {
    for (int q = 0; q < 5; ++q) std::fill(rs[q], rs[q] + sc, 0.0);
    // x faces, row by row.
    for (int r = 0; r < rows_; ++r) {
      face_fluxes(std::size_t(row_start(s, r) ), 1, nx + 1, 0, frow);
      for (int q = 0; q < 5; ++q) {
        double* __restrict out = rs[q] + std::size_t(r) * nx;
        const double* __restrict fq = frow[q];
#pragma omp simd
        for (int i = 0; i < nx; ++i) out[i] += fq[i] * xlo[i] - fq[i + 1] * xhi[i];
      }
    }
    // y faces inside a 3D slab: each face row goes to the rows below and above it.
    if (dims == 3) {
      const double* ylo = grid_.lo_weights(1).data() + g[1];
      const double* yhi = grid_.hi_weights(1).data() + g[1];
      for (int jf = 0; jf <= rows_; ++jf) {
        face_fluxes(std::size_t(row_start(s, jf)), st[1], nx, 1, fy);
        for (int q = 0; q < 5; ++q) {
          const double* __restrict fq = fy[q];
          if (jf > 0) {
            double* __restrict below = rs[q] + std::size_t(jf - 1) * nx;
            const double wb = yhi[jf - 1];
#pragma omp simd
            for (int i = 0; i < nx; ++i) below[i] -= wb * fq[i];
          }
          if (jf < rows_) {
            double* __restrict above = rs[q] + std::size_t(jf) * nx;
            const double wa = ylo[jf];
#pragma omp simd
            for (int i = 0; i < nx; ++i) above[i] += wa * fq[i];
          }
        }
      }
    }
    // Outer faces (y in 2D, z in 3D): the upper face plane becomes the next slab's lower one.
    if (outer_ >= 0) {
      outer_faces(s + 1, fhi);
      const double wl = grid_.lo_weights(outer_)[std::size_t(g[outer_] + s)];
      const double wh = grid_.hi_weights(outer_)[std::size_t(g[outer_] + s)];
      for (int q = 0; q < 5; ++q) {
        double* __restrict out = rs[q];
        const double* __restrict lo = flo[q];
        const double* __restrict hi = fhi[q];
#pragma omp simd
        for (std::size_t i = 0; i < sc; ++i) out[i] += wl * lo[i] - wh * hi[i];
      }
      std::swap(flo, fhi);
    }
    // Axisymmetric source: +p dx dr in the radial momentum, i.e. p / r per volume.
    if (axisym) {
      const double wsrc = grid_.source_weights()[std::size_t(g[1] + s)];
      const double* __restrict p = w_[4].data() + row_start(s, 0);
      double* __restrict out = rs[2];
#pragma omp simd
      for (int i = 0; i < nx; ++i) out[i] += wsrc * p[i];
    }
    for (int r = 0; r < rows_; ++r) {
      std::array<const double*, 5> rr;
      for (int q = 0; q < 5; ++q) rr[q] = rs[q] + std::size_t(r) * nx;
      sink(row_start(s, r), nx, rr);
    }
  }
}

template <class Sink>
void FvOperator::sweep(Sink&& sink) {
  ensure_workspaces();
  const int slabs = slabs_;
#pragma omp parallel
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int s0 = int(std::int64_t(slabs) * t / nt), s1 = int(std::int64_t(slabs) * (t + 1) / nt);
    if (s1 > s0) slab_range(s0, s1, workspaces_[std::size_t(t)], sink);
  }
}

void FvOperator::residual(Fields& r) {
  const double* act = act_.data();
  auto store = [&](Index c, int nx, std::array<const double*, 5> rr) {
    for (int q = 0; q < 5; ++q)
      for (int i = 0; i < nx; ++i) r[q][std::size_t(c + i)] = act[c + i] * rr[q][i];
  };
  sweep(store);
}

void FvOperator::residual_and_update(const StageUpdate& up) {
  const double* act = act_.data();
  auto apply = [&](Index c, int nx, std::array<const double*, 5> rr) { update_row(up, c, nx, rr, act); };
  sweep(apply);
}

void FvOperator::update(const StageUpdate& up, const Fields& r) {
  const IndexBox box = grid_.interior();
  const Index sy = grid_.strides()[1], sz = grid_.strides()[2];
  const int nx = box.hi[0] - box.lo[0];
#pragma omp parallel for collapse(2) schedule(static)
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j) {
      const Index c = box.lo[0] + sy * j + sz * k;
      update_row(up, c, nx, {r[0].data() + c, r[1].data() + c, r[2].data() + c, r[3].data() + c, r[4].data() + c},
                 act_.data());
    }
}

} // namespace shockfrac::fluid
