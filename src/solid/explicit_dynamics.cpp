// Explicit central difference (physics.md 3.4): M a = f_ext - f_int, v(n+1/2) = v(n-1/2) + dt a,
// u(n+1) = u(n) + dt v(n+1/2); then Tuler-Butcher damage and erosion (physics.md 1.4). The hot
// loops are OpenMP-parallel over contiguous element ranges, the nodal force assembled by its
// owners (force_assembly.hpp): the same bits on any number of threads.
//
// Energy budget (physics.md 6.2) at integer levels n; F^n = f_ext^n - f_int^n, the nodal force:
//   W_in += f_ext^n . (u^(n+1) - u^(n-1)) / 2, i.e. the trapezoid dt/2 v^(n+1/2) . (f^n + f^(n+1));
//   E_k^n = v^(n+1/2) M v^(n+1/2) / 2 - dt/2 v^(n+1/2) . F^n, i.e. v^(n-1/2) M v^(n+1/2) / 2;
//   E_s^n = u^n K(D^n) u^n / 2.
// From M (v^(n+1/2) - v^(n-1/2)) = dt F^n: E_k^(n+1) - E_k^n = dt/2 v^(n+1/2) . (F^n + F^(n+1)),
// and for a linear element dt/2 v^(n+1/2) . K (u^n + u^(n+1)) = E_s^(n+1) - E_s^n exactly: the
// budget closes to round-off for constant steps (this E_k also covers the half step that starts a
// run; E_k at integer steps from (v^(n-1/2) + v^(n+1/2)) / 2 would leave O(dt^2)). E_k needs
// v^(n+1/2): the budget is one step behind the state. A change of D between levels releases
// dD (1/2) eps^n : C0 : eps^(n+1) (E_d); the bulk viscosity's work is the same trapezoid (E_q);
// erosion takes the element's strain energy and v M v / 2 of the nodal mass removed (E_er).
// Steps that vary leave O(d(dt) dt) per change.
#include "core/error.hpp"
#include "solid/solid_model_impl.hpp"
#include "solid/tet4_block.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <omp.h>
#include <utility>

namespace shockfrac::solid {

namespace {

double contract(const Sym6& s, const Sym6& e) {
  return s[0] * e[0] + s[1] * e[1] + s[2] * e[2] + 2.0 * (s[3] * e[3] + s[4] * e[4] + s[5] * e[5]);
}

/// Elastic stress (returned), strain energy and internal force of element e of type T, the force
/// from the stress minus the bulk-viscosity pressure q (Pa); and the volumetric strain rate (1/s).
template <ElementType T>
struct Kernel;

Sym6 minus_pressure(Sym6 s, double q) {
  s[0] -= q, s[1] -= q, s[2] -= q;
  return s;
}

template <>
struct Kernel<ElementType::tet4> {
  static constexpr int npe = 4, nc = 3;
  static Sym6 stress(const SolidModel::Impl& m, std::size_t e, const std::uint32_t* n, double lam,
                     double mu, double q, double& energy, std::array<double, 12>& f) {
    std::array<double, 12> u;
    for (int a = 0; a < 4; ++a)
      for (int k = 0; k < 3; ++k) u[3 * a + k] = m.u[3 * n[a] + k];
    const double volume = m.tet_packed[e][9];
    const std::array<double, 12> g = m.tet_gradients(e);
    const Sym6 eps = tet4_strain(g, u);
    const Sym6 s = hooke(eps, lam, mu);
    energy += 0.5 * volume * contract(s, eps);
    f = tet4_force(g, volume, q > 0.0 ? minus_pressure(s, q) : s);
    return s;
  }
  static double volumetric_rate(const SolidModel::Impl& m, std::size_t e, const std::uint32_t* n) {
    std::array<double, 12> v;
    for (int a = 0; a < 4; ++a)
      for (int k = 0; k < 3; ++k) v[3 * a + k] = m.v[3 * n[a] + k];
    const Sym6 d = tet4_strain(m.tet_gradients(e), v);
    return d[0] + d[1] + d[2];
  }
  static double sigma1(const Sym6& s) { return max_principal(s); }
};

template <>
struct Kernel<ElementType::tri3> {
  static constexpr int npe = 3, nc = 2;
  static Sym6 stress(const SolidModel::Impl& m, std::size_t e, const std::uint32_t* n, double lam,
                     double mu, double q, double& energy, std::array<double, 12>& f) {
    std::array<double, 6> u;
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 2; ++k) u[2 * a + k] = m.u[2 * n[a] + k];
    const auto& g = m.tri[e];
    const Sym6 eps = axi_tri3_strain(g, u);
    const Sym6 s = hooke(eps, lam, mu);
    energy += 0.5 * g.weight * contract(s, eps);
    const auto fe = axi_tri3_force(g, q > 0.0 ? minus_pressure(s, q) : s);
    std::copy(fe.begin(), fe.end(), f.begin());
    return s;
  }
  static double volumetric_rate(const SolidModel::Impl& m, std::size_t e, const std::uint32_t* n) {
    std::array<double, 6> v;
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 2; ++k) v[2 * a + k] = m.v[2 * n[a] + k];
    const Sym6 d = axi_tri3_strain(m.tri[e], v); // hoop rate v_r / r included
    return d[0] + d[1] + d[2];
  }
  static double sigma1(const Sym6& s) { return max_principal_axi(s); }
};

template <>
struct Kernel<ElementType::bar2> {
  static constexpr int npe = 2, nc = 1;
  static Sym6 stress(const SolidModel::Impl& m, std::size_t e, const std::uint32_t* n, double lam,
                     double mu, double q, double& energy, std::array<double, 12>& f) {
    const double inv_h = m.bar_inv_length[e];
    const double eps = (m.u[n[1]] - m.u[n[0]]) * inv_h;
    const double sxx = (lam + 2.0 * mu) * eps;
    energy += 0.5 * sxx * eps / inv_h;
    f[0] = -(sxx - q), f[1] = sxx - q;
    return {sxx, lam * eps, lam * eps, 0.0, 0.0, 0.0};
  }
  static double volumetric_rate(const SolidModel::Impl& m, std::size_t e, const std::uint32_t* n) {
    return (m.v[n[1]] - m.v[n[0]]) * m.bar_inv_length[e];
  }
  static double sigma1(const Sym6& s) { return std::max(s[0], s[1]); }
};

template <ElementType T>
void element_share(SolidModel::Impl& m, double dt, int t, int team) {
  using K = Kernel<T>;
  using Sums = SolidModel::Impl::ElementSums;
  const double lam0 = m.material.lambda0(), mu0 = m.material.mu0();
  const bool damage = m.material.damage_enabled && dt > 0.0;
  const bool scattered = !m.strength.empty(); // physics.md 6.5: a threshold per element
  const double threshold = !damage     ? std::numeric_limits<double>::infinity()
                           : scattered ? m.strength_min
                                       : m.material.damage.sigma_star;
  const auto& bv = m.options.bulk_viscosity;
  const bool viscous = bv.enabled();
  const bool track_stiffness = !m.stiffness_k.empty(); // physics.md 6.2: E_d
  const double rho = m.material.rho, C = m.material.C_L();
  ForceAssembly& plan = m.assembly;
  const int nt = plan.threads; // small meshes: one
  double* f = m.fint.data();
  const std::uint32_t* conn = m.mesh.connectivity.data();
  const NonlocalAverage* nonlocal = m.nonlocal.get();
  const double pending_dt = damage ? m.pending_dt : 0.0;
  const bool first_of_window = m.window_passes == 0; // the window's sum starts at this pass
  auto& sc = m.scratch[t];
  // Skips sigma_1 where it cannot beat the thread's running peak (local damage).
  double s1max = -std::numeric_limits<double>::infinity(), xi = 0.0;
  std::array<double, 12> fe{};
  Sums sums; // of the current block
  // Nonlocal: sigma_1 into the window's sum, the bin maxima and the peak, in element order.
  const auto note = [&](std::uint32_t e, double s1) {
    if (dt > 0.0) m.sigma1_sum[e] = first_of_window ? s1 : m.sigma1_sum[e] + s1;
    m.nonlocal->note(t, e, s1);
    if (s1 > sums.s1max) sums.s1max = s1, sums.s1element = e;
  };
  const auto erode = [&](std::size_t e) {
    m.states[e].eroded = true;
    m.states[e].eroded_time = m.time;
    sc.eroded.push_back(static_cast<std::uint32_t>(e));
  };
  const auto note_sigma1 = [&] { // of the queued block (lanes past its size: earlier values)
    max_principal(sc.block, sc.block_sigma1);
    for (int i = 0; i < sc.block_size; ++i) note(sc.block_element[i], sc.block_sigma1[i]);
    sc.block_size = 0;
  };
  // Before the stress: the element's deferred slot cleared, its release advanced; false if it is
  // (or is now) eroded.
  const auto prepare = [&](std::size_t e) {
    if (const std::int32_t slot = plan.slot[e]; slot >= 0)
      std::fill_n(&plan.deferred[std::size_t(slot) * K::npe * K::nc], K::npe * K::nc, 0.0);
    auto& st = m.states[e];
    if (st.eroded) return false;
    if (m.material.failed(st) && dt > 0.0) { // releasing its stress before it is removed
      st.release =
          m.release_rate.empty() ? 0.0 : std::max(0.0, st.release - dt * m.release_rate[e]);
      if (st.release == 0.0) {
        erode(e);
        return false;
      }
    }
    return true;
  };
  // After it (stress s, strain energy ee, nodal force at stiffness factor k, bulk-viscosity power
  // q_power): the energies, sigma_1, damage, erosion and the force into the nodes.
  const auto complete = [&](std::size_t e, double k, const Sym6& s, double ee,
                            const std::array<double, 12>& force, double q_power) {
    const std::uint32_t* n = conn + e * K::npe;
    auto& st = m.states[e];
    const bool counted = m.counts(e); // a partitioned run's energies: owned elements only
    if (counted) sums.energy += ee;
    if (track_stiffness && k < 1.0 && k != m.stiffness_k[e]) {
      // E_d: the stiffness factor fell since the last pass (whatever drives it): -dk (1/2)
      // eps^(n-1) : C0 : eps^n, eps^(n-1) = eps^n - dt eps(v^(n-1/2)), V s : eps(v) = v . f_e +
      // q V div v.
      double vf = q_power;
      for (int a = 0; a < K::npe; ++a)
        for (int c = 0; c < K::nc; ++c) vf += m.v[n[a] * K::nc + c] * force[a * K::nc + c];
      // At k = 0 (D = 1) ee and f_e vanish: the undamaged energy from the strains instead.
      if (counted)
        sums.released += (m.stiffness_k[e] - k) *
                         (k > 0.0 ? (ee - 0.5 * dt * vf) / k : m.undamaged_energy(e, dt));
      m.stiffness_k[e] = k;
    }
    bool fails = false;
    if (nonlocal) { // physics.md 6.1: the last window's average drives its damage
      if constexpr (T == ElementType::tet4) { // sigma_1 later, a block at a time
        for (int c = 0; c < 6; ++c) sc.block[c][sc.block_size] = s[c];
        sc.block_element[sc.block_size] = static_cast<std::uint32_t>(e);
        if (++sc.block_size == max_principal_block) note_sigma1();
      } else {
        note(static_cast<std::uint32_t>(e), K::sigma1(s));
      }
      const double own = scattered ? m.strength[e] : threshold;
      fails = pending_dt > 0.0 && m.sigma_bar[e] > own &&
              m.material.advance_damage(st, m.sigma_bar[e], pending_dt, own);
    } else if (max_principal_may_exceed(s, std::min(threshold, s1max))) {
      const double s1 = K::sigma1(s);
      if (s1 > s1max) s1max = s1;
      if (s1 > sums.s1max) sums.s1max = s1, sums.s1element = static_cast<std::uint32_t>(e);
      fails = damage && (scattered ? m.material.advance_damage(st, s1, dt, m.strength[e])
                                   : m.material.advance_damage(st, s1, dt));
    }
    if (fails && m.release_rate.empty()) { // the paper's erosion: removed at once
      erode(e);
      return;
    }
    if (const std::int32_t slot = plan.slot[e]; slot < 0) {
      for (int a = 0; a < K::npe; ++a)
        for (int c = 0; c < K::nc; ++c) f[n[a] * K::nc + c] += force[a * K::nc + c];
    } else {
      double* deferred = &plan.deferred[std::size_t(slot) * K::npe * K::nc];
      for (int a = 0; a < K::npe; ++a)
        for (int c = 0; c < K::nc; ++c)
          (plan.shared[n[a]] ? deferred[a * K::nc + c] : f[n[a] * K::nc + c]) +=
              force[a * K::nc + c];
    }
  };
  // tet4 without bulk viscosity: the stresses of tet4_lanes elements at once (tet4_block.hpp).
  constexpr bool blocked = T == ElementType::tet4;
  const bool by_lanes = blocked && !viscous;
  for (int r = t; r < nt; r += team) // the ranges of this thread (all of them if alone)
    for (std::size_t b0 = plan.range[r]; b0 < plan.range[r + 1]; b0 += ForceAssembly::block) {
      sums = Sums{};
      const std::size_t b1 = std::min(b0 + ForceAssembly::block, plan.range[r + 1]);
      if constexpr (blocked)
        if (by_lanes) {
          Tet4Block& kb = sc.tet4;
          std::array<bool, tet4_lanes> live;
          for (std::size_t c0 = b0; c0 < b1; c0 += tet4_lanes) {
            const int count = static_cast<int>(std::min<std::size_t>(tet4_lanes, b1 - c0));
            for (int i = 0; i < count; ++i) {
              live[i] = prepare(c0 + i);
              kb.k[i] = live[i] ? m.material.stiffness_factor(m.states[c0 + i]) : 0.0;
            }
            tet4_block(&m.tet_packed[c0], conn + 4 * c0, m.u.data(), lam0, mu0, count, kb);
            for (int i = 0; i < count; ++i) {
              if (!live[i]) continue;
              for (int j = 0; j < 12; ++j) fe[j] = kb.f[j][i];
              complete(c0 + i, kb.k[i],
                       {kb.s[0][i], kb.s[1][i], kb.s[2][i], kb.s[3][i], kb.s[4][i], kb.s[5][i]},
                       kb.energy[i], fe, 0.0);
            }
          }
        }
      if (!by_lanes)
        for (std::size_t e = b0; e < b1; ++e) {
          if (!prepare(e)) continue;
          const std::uint32_t* n = conn + e * K::npe;
          const double k = m.material.stiffness_factor(m.states[e]);
          double q = 0.0, q_power = 0.0; // bulk viscosity, Pa, in a compressing element; q V div v
          if (viscous) {
            const double h = m.element_size[e], rate = K::volumetric_rate(m, e, n);
            const double d = std::min(rate, 0.0);
            const double speed = bv.linear * C - bv.quadratic * h * d;
            q = rho * h * speed * (-d);
            xi = std::max(xi, m.viscous_xi_per_speed[e] * speed);
            // E_q: dt/2 v^(n-1/2) . (f_q^(n-1) + f_q^n), f_q = -q V grad(div).
            q_power = q * m.element_volume[e] * rate;
            if (m.counts(e))
              sums.viscous_work -= 0.5 * dt * m.element_volume[e] * (m.viscous_q[e] * rate + q * d);
            m.viscous_q[e] = q;
          }
          double ee = 0.0; // J, this element's strain energy
          const Sym6 s = K::stress(m, e, n, k * lam0, k * mu0, q, ee, fe);
          complete(e, k, s, ee, fe, q_power);
        }
      if (sc.block_size > 0) note_sigma1(); // the block's sigma_1 before its sums
      m.element_sums[b0 / ForceAssembly::block] = sums;
    }
  sc.viscous_xi = xi;
  if (nt > 1) {
#pragma omp barrier
    add_deferred_forces(plan, K::nc, f, t, team);
  }
}

} // namespace

void SolidModel::Impl::element_share(double dt, int t, int team) {
  switch (mesh.type) {
  case ElementType::tet4:
    return solid::element_share<ElementType::tet4>(*this, dt, t, team);
  case ElementType::tri3:
    return solid::element_share<ElementType::tri3>(*this, dt, t, team);
  case ElementType::bar2:
    return solid::element_share<ElementType::bar2>(*this, dt, t, team);
  }
}

void SolidModel::Impl::start_element_pass() {
  for (auto& sc : scratch) sc.eroded.clear();
  element_sums.resize((states.size() + ForceAssembly::block - 1) / ForceAssembly::block);
  // physics.md 6.2: the level of the last pass becomes the budget level.
  ledger.strain = strain_energy;
  ledger.damage += std::exchange(ledger.damage_new, 0.0);
  ledger.eroded += std::exchange(ledger.eroded_new, 0.0);
  ledger.viscous += std::exchange(ledger.viscous_new, 0.0);
}

void SolidModel::Impl::element_pass(double dt) {
  start_element_pass();
#pragma omp parallel num_threads(assembly.threads)
  element_share(dt, omp_get_thread_num(), omp_get_num_threads());
  finish_element_pass(dt);
}

void SolidModel::Impl::finish_element_pass(double dt) {
  if (nonlocal) finish_nonlocal_pass(dt);
  strain_energy = 0.0;
  double xi = 0.0;
  for (const auto& sc : scratch) xi = std::max(xi, sc.viscous_xi);
  if (xi > viscous_xi * (1.0 + 1e-12))
    throw NumericalError(fmt::format("solid: at t = {:.6g} s (step {}) the bulk viscosity's "
                                     "damping ratio {:.4g} exceeds the {:.4g} of the stable step: "
                                     "a volumetric strain rate beyond h |d| / C_L = {}",
                                     time, steps, xi, viscous_xi, viscous_rate_allowance));
  current = PeakStress{-std::numeric_limits<double>::infinity(), {}, time, 0};
  for (const auto& b : element_sums) { // in element order
    strain_energy += b.energy;
    ledger.damage_new += b.released;
    ledger.viscous_new += b.viscous_work;
    if (b.s1max > current.value) current.value = b.s1max, current.element = b.s1element;
  }
  if (!std::isfinite(strain_energy))
    throw NumericalError(fmt::format("solid: the strain energy is not finite at t = {:.6g} s "
                                     "(step {}); the step or the load is unstable",
                                     time, steps));
  if (!std::isfinite(current.value)) current.value = 0.0; // every element eroded
  current.position = centroid(current.element);
  if (current.value > peak.value) peak = current;
}

void SolidModel::Impl::node_share(double dt, double dt_mid, int t, int team) {
  const std::size_t ndof = u.size(), blocks = node_sums.size();
  double* pu = u.data();
  double* pv = v.data();
  double* f = fint.data();
  const double* pm = inv_mass.data();
  const double* pe = fext.data();
  for (std::size_t b = blocks * t / team; b < blocks * (t + 1) / team; ++b) {
    const auto begin = static_cast<std::ptrdiff_t>(b * node_block);
    const auto end = static_cast<std::ptrdiff_t>(std::min(ndof, (b + 1) * node_block));
    double ev0 = 0.0, ev1 = 0.0, mvv = 0.0, fv = 0.0;
#pragma omp simd reduction(+ : ev0, ev1, mvv, fv)
    for (std::ptrdiff_t d = begin; d < end; ++d) {
      const double F = pe[d] - f[d];
      ev0 += pe[d] * pv[d];
      pv[d] += dt_mid * F * pm[d];
      pu[d] += dt * pv[d];
      f[d] = 0.0;
      ev1 += pe[d] * pv[d];
      fv += F * pv[d];
      mvv += pm[d] > 0.0 ? pv[d] * pv[d] / pm[d] : 0.0;
    }
    node_sums[b] = {ev0, ev1, mvv, fv};
  }
}

void SolidModel::Impl::finish_node_pass(double dt, double dt_before) {
  NodeSums total;
  for (const auto& b : node_sums) // in dof order
    total.ev0 += b.ev0, total.ev1 += b.ev1, total.mvv += b.mvv, total.fv += b.fv;
  ledger.work += ledger.work_ahead + 0.5 * dt_before * total.ev0; // the step before this one
  ledger.work_ahead = 0.5 * dt * total.ev1;
  ledger.kinetic = 0.5 * total.mvv - 0.5 * dt * total.fv;
}

void SolidModel::Impl::node_pass(double dt, double dt_mid) {
  node_sums.resize((u.size() + node_block - 1) / node_block);
#pragma omp parallel num_threads(assembly.threads)
  node_share(dt, dt_mid, omp_get_thread_num(), omp_get_num_threads());
  finish_node_pass(dt, dt_prev);
}

void SolidModel::Impl::finish_nonlocal_pass(double dt) {
  pending_dt = 0.0; // applied by this pass
  if (dt > 0.0) ++window_passes, window_dt += dt;
  if (window_passes < window_length) return;
  const double threshold = strength.empty() ? material.damage.sigma_star : strength_min;
  const double inv_n = 1.0 / window_passes;
  const auto ne = static_cast<std::ptrdiff_t>(states.size());
#pragma omp parallel num_threads(assembly.threads)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    nonlocal->finish_pass_share(t, team); // bin maxima of the window
#pragma omp for schedule(static)
    for (std::ptrdiff_t e = 0; e < ne; ++e)
      sigma_bar[e] = !states[e].eroded && nonlocal->may_exceed(e, threshold)
                         ? inv_n * nonlocal->average(e, sigma1_sum.data())
                         : -std::numeric_limits<double>::infinity();
    nonlocal->start_pass_share(t, team); // after the loop's barrier
  }
  pending_dt = window_dt; // the next pass starts the next window's sum (no clearing)
  window_passes = 0, window_dt = 0.0;
}

CriticalZone SolidModel::Impl::near_critical_zone() const {
  CriticalZone z;
  const double d_near = CriticalZone::fraction * options.damage.D_c;
  for (std::size_t e = 0; e < states.size(); ++e) {
    if (states[e].D < d_near) continue;
    const Vec3 c = centroid(e);
    for (int k = 0; k < 3; ++k) {
      z.min[k] = z.elements ? std::min(z.min[k], c[k]) : c[k];
      z.max[k] = z.elements ? std::max(z.max[k], c[k]) : c[k];
    }
    ++z.elements;
  }
  return z;
}

void SolidModel::Impl::process_erosions() {
  std::vector<std::uint32_t> eroded;
  for (const auto& sc : scratch) eroded.insert(eroded.end(), sc.eroded.begin(), sc.eroded.end());
  remove_elements(eroded);
  if (erode_dangling)
    for (const auto e : eroded) fail_dangling_neighbours(e);
}

bool SolidModel::Impl::dangling(std::size_t e) const {
  const int nf = faces_per_element(mesh.type), npe = nodes_per_element(mesh.type);
  int intact_faces = 0, eroded_faces = 0, free_nodes = 0;
  for (int f = 0; f < nf; ++f) {
    const auto nb = mesh.adjacency[e * nf + f];
    if (nb >= 0) (states[nb].eroded ? eroded_faces : intact_faces) += 1;
  }
  for (int a = 0; a < npe; ++a) free_nodes += intact[mesh.node(e, a)] == 1;
  // No intact face neighbour: held by edges or corners only, a hinge; one: a sliver if a corner
  // is free.
  return eroded_faces > 0 && (intact_faces == 0 || (intact_faces == 1 && free_nodes > 0));
}

void SolidModel::Impl::fail_dangling_neighbours(std::uint32_t eroded) {
  const int nf = faces_per_element(mesh.type);
  for (int f = 0; f < nf; ++f) {
    const auto nb = mesh.adjacency[eroded * nf + f];
    if (nb < 0 || states[nb].eroded || material.failed(states[nb]) || !dangling(nb)) continue;
    states[nb].D = std::max(states[nb].D, material.damage.D_c); // released, then eroded
  }
}

void SolidModel::Impl::remove_elements(std::vector<std::uint32_t> eroded) {
  std::sort(eroded.begin(), eroded.end());
  if (events.empty() && !eroded.empty()) {
    critical_zone = near_critical_zone();
    peak_before_fracture = peak;
  }
  const int npe = nodes_per_element(mesh.type);
  for (const auto e : eroded) {
    ErosionEvent ev;
    ev.time = time;
    ev.element = e;
    ev.position = centroid(e);
    // physics.md 6.2 E_er: the strain energy at the stiffness k of its last pass leaves E_s; with
    // its force dropped at this level, k (1/2) eps^(n-1) : C0 : eps^n closes the budget; and
    // v M v / 2 of the mass taken off the nodes.
    // An element removed at the end of its release was not part of this pass's E_s.
    const double k = stiffness_k.empty() ? 1.0 : stiffness_k[e];
    const bool own = counts(e); // a partitioned run's energies: owned elements only
    if (own && states[e].release > 0.0) strain_energy -= k * undamaged_energy(e, 0.0);
    if (own) ledger.eroded_new += k * undamaged_energy(e, dt_last);
    for (int a = 0; a < npe; ++a) {
      const auto n = mesh.node(e, a);
      const double dm = element_mass[e * npe + a];
      ev.mass_removed += dm;
      for (int c = 0; c < nc; ++c) ev.momentum_removed[c] += dm * v[n * nc + c];
      if (own)
        for (int c = 0; c < nc; ++c) ledger.eroded_new += 0.5 * dm * v[n * nc + c] * v[n * nc + c];
    }
    detach(e);
    events.push_back(ev);
  }
  rebuild_surface();
}

void SolidModel::Impl::detach(std::uint32_t e) {
  const int npe = nodes_per_element(mesh.type);
  for (int a = 0; a < npe; ++a) {
    const auto n = mesh.node(e, a);
    if (--intact[n] == 0) {
      mass[n] = 0.0;
      for (int c = 0; c < nc; ++c) inv_mass[n * nc + c] = 0.0, v[n * nc + c] = 0.0;
    } else {
      mass[n] -= element_mass[e * npe + a];
      for (int c = 0; c < nc; ++c)
        if (inv_mass[n * nc + c] != 0.0) inv_mass[n * nc + c] = 1.0 / mass[n];
    }
  }
  if (nonlocal) nonlocal->remove(e);
}

StepReport SolidModel::step(double dt) {
  auto& m = *impl_;
  if (!(dt > 0.0) || dt > stable_dt() * (1.0 + 1e-12))
    throw InputError(fmt::format("solid: time step {:.6g} s refused: the stable step is {:.6g} s "
                                 "(dt_safety {} x critical {:.6g} s, smallest element {:.4g} m, "
                                 "C_L = {:.1f} m/s)",
                                 dt, stable_dt(), m.options.dt_safety, m.critical_dt, m.h_min,
                                 m.material.C_L()));
  if (static_cast<int>(m.scratch.size()) != omp_get_max_threads())
    m.set_threads(omp_get_max_threads());
  const StepReport report = m.advance(dt);
  m.close_ledger();
  return report;
}

StepReport SolidModel::Impl::advance(double dt) {
  const double dt_mid = 0.5 * (dt_prev + dt), dt_before = dt_prev;
  node_sums.resize((u.size() + node_block - 1) / node_block);
  dt_prev = dt_last = dt;
  time += dt;
  start_element_pass();
  // One region: the nodes, then (after every node moved) the elements and their shared forces.
#pragma omp parallel num_threads(assembly.threads)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    node_share(dt, dt_mid, t, team);
#pragma omp barrier
    element_share(dt, t, team);
  }
  finish_node_pass(dt, dt_before);
  finish_element_pass(dt);
  return finish_step();
}

StepReport SolidModel::Impl::advance_elements(double dt) {
  dt_prev = dt_last = dt;
  time += dt;
  element_pass(dt);
  return finish_step();
}

StepReport SolidModel::Impl::finish_step() {
  ++steps;
  StepReport report;
  for (const auto& sc : scratch) report.eroded += sc.eroded.size();
  if (report.eroded > 0) {
    process_erosions();
    report.topology_changed = true;
  }
  return report;
}

void SolidModel::Impl::close_ledger() {
  auto& L = ledger;
  if (steps == 1) L.initial = L.kinetic + L.strain; // level 0
  L.work_max = std::max(L.work_max, L.work);
  const double residual =
      L.work + L.initial - (L.kinetic + L.strain + L.damage + L.eroded + L.viscous);
  L.residual_max = std::max(L.residual_max, std::abs(residual));
}

EnergyBalance SolidModel::energy_balance() const {
  const auto& m = *impl_;
  const auto& L = m.ledger;
  const double f = body_factor();
  if (m.steps == 0)
    return {m.time, 0.0, kinetic_energy(), strain_energy(), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  return {m.time - m.dt_last, f * L.work,    f * L.kinetic, f * L.strain,   f * L.damage,
          f * L.eroded,       f * L.viscous, f * L.initial, f * L.work_max, f * L.residual_max};
}

} // namespace shockfrac::solid

namespace shockfrac::solid {

void SolidModel::fail(std::span<const std::uint32_t> elements) {
  auto& m = *impl_;
  for (const auto e : elements) {
    if (e >= m.states.size())
      throw InputError(fmt::format("solid: fail element {} of {}", e, m.states.size()));
    auto& st = m.states[e];
    if (!st.eroded) st.D = std::max(st.D, m.material.damage.D_c); // the next step releases it
  }
}

} // namespace shockfrac::solid

namespace shockfrac::solid {

DamageHistory SolidModel::damage_history() const {
  const auto& m = *impl_;
  DamageHistory h;
  h.D.resize(m.states.size());
  h.removed.resize(m.states.size());
  for (std::size_t e = 0; e < m.states.size(); ++e) {
    h.D[e] = m.states[e].D;
    h.removed[e] = m.removed(e);
  }
  return h;
}

void SolidModel::inherit_damage(const DamageHistory& h) {
  auto& m = *impl_;
  if (m.steps > 0)
    throw InputError("solid: damage can be inherited only before the first step (a new shot)");
  if (h.D.size() != m.states.size() || h.removed.size() != m.states.size())
    throw InputError(fmt::format("solid: the inherited damage has {} elements, the mesh {}",
                                 h.D.size(), m.states.size()));
  for (std::size_t e = 0; e < m.states.size(); ++e) {
    auto& st = m.states[e];
    st.D = h.D[e];
    if (h.removed[e]) {
      st.eroded = true;
      m.detach(static_cast<std::uint32_t>(e));
      ++m.inherited_removed;
    }
    if (!m.stiffness_k.empty()) m.stiffness_k[e] = m.material.stiffness_factor(st);
  }
  m.rebuild_surface();
}

} // namespace shockfrac::solid
