// Nonlocal (integral) average of the maximum principal stress (physics.md 6.1): the damage of
// element e is driven by sigma_bar(e) = sum_f W(e, f) sigma_1(f) / sum_f W(e, f) over the intact
// elements f within l of e, with W = w(|x_e - x_f|) V_f and w(r) = (1 - r^2/l^2)^2.
#pragma once

#include "core/state_archive.hpp"
#include "solid/mesh.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace shockfrac::solid {

/// w(r) for r^2 = r2 and l^2 = l2: (1 - r2/l2)^2 inside the support, 0 outside.
inline double nonlocal_kernel(double r2, double l2) {
  const double c = 1.0 - r2 / l2;
  return c > 0.0 ? c * c : 0.0;
}

/// Axisymmetric weight of a source ring (meridian area A_f at radius r_f, revolved volume
/// V_f = 2 pi r_f A_f) seen from a point at radius r_e, axial distance dx: the kernel integrated
/// over the ring, A_f r_f integral_0^2pi w(d(theta)) dtheta with
/// d^2 = dx^2 + r_e^2 + r_f^2 - 2 r_e r_f cos(theta), in closed form. It reduces to
/// V_f w(|x_e - x_f|) on the axis and makes an axisymmetric field's average the 3D one.
double revolved_weight(double dx, double r_e, double r_f, double revolved_volume, double length);

/// Neighbour lists (CSR, built once from uniform bins of size l, pruned on erosion) and the
/// weighted average. Element positions are centroids in the mesh frame: 3D (x, y, z) with mirror
/// images across the symmetry planes the mesh has (y = 0, z = 0), axisymmetric (x, r) with the
/// revolved weight, 1D (x).
class NonlocalAverage {
public:
  NonlocalAverage(const Mesh& mesh, std::span<const std::array<double, 3>> centroids,
                  std::span<const double> volumes, double length);

  /// sigma_bar of element e from one value per element (entries of removed elements unused).
  double average(std::size_t e, const double* value) const {
    const std::uint64_t b = start_[e], n = b + live_[e];
    double s = 0.0;
    for (std::uint64_t j = b; j < n; ++j) s += weight_[j] * value[neighbour_[j]];
    return total_[e] > 0.0 ? s / total_[e] : value[e];
  }
  /// Removes element e from every list: it neither gives nor receives.
  void remove(std::uint32_t e);

  // Per window of passes: which elements may see an average above a threshold. start_pass, then
  // note() every live element's value from its thread (below reserve_threads), then finish_pass().
  void reserve_threads(int threads);
  void start_pass();
  void note(int thread, std::size_t e, double value) {
    double& m = thread_max_[thread][bin_[e]];
    m = value > m ? value : m;
  }
  void finish_pass();
  // The same from inside a parallel region, thread t of a team: finish_pass_share (its bins; ends
  // with a barrier), then, after every thread read the bin maxima it needs, start_pass_share.
  void finish_pass_share(int t, int team);
  void start_pass_share(int t, int team);
  /// True if some neighbour of e may have a value above `threshold` at the last finished pass:
  /// the largest value over the bins within one bin (l) of e's bin.
  bool may_exceed(std::size_t e, double threshold) const { return reach_max_[bin_[e]] > threshold; }

  double weight_sum(std::size_t e) const { return total_[e]; } // m^3 (the kernel's volume)
  /// The live neighbours of e and their weights W(e, f) (m^3), in list order.
  std::vector<std::pair<std::uint32_t, double>> list(std::size_t e) const;

  /// Checkpoint (physics.md 6.6): the pruned lists and the bin maxima, saved or restored through
  /// `io` (core::StateSaver or StateLoader; defined in solid_state.cpp).
  template <class Io, class Self>
  static void visit_state(Io& io, Self& self);

private:
  std::vector<std::uint64_t> start_;
  std::vector<std::uint32_t> live_;      // live entries of each list
  std::vector<std::uint32_t> neighbour_; // CSR entries
  std::vector<float> weight_;            // W(e, f), m^3
  std::vector<double> total_;            // sum of the live weights of each list
  // Bins of size l over the centroids: every element's bin, and per bin the largest value over
  // the bins within one bin of it (the reach of the kernel).
  std::array<int, 3> nbins_{1, 1, 1};
  std::vector<std::uint32_t> bin_;
  std::vector<double> reach_max_;
  std::vector<std::vector<double>> thread_max_; // per thread and bin
};

} // namespace shockfrac::solid
