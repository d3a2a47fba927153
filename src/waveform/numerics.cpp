// Golden-section search and adaptive Gauss-Kronrod quadrature (see numerics.hpp).
#include "waveform/numerics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace shockfrac::waveform {
namespace {

// Kronrod nodes on [-1, 1] (positive half, descending) and weights; odd entries (1, 3, 5, 7) are
// the 7-point Gauss-Legendre nodes, with Gauss weights below.
constexpr std::array<double, 8> xk{
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> wk{
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> wg{
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Estimate {
  double kronrod;
  double gauss;
};

Estimate gk15(const std::function<double(double)>& f, double a, double b) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  double k = wk[7] * fc, g = wg[3] * fc;
  for (int i = 0; i < 7; ++i) {
    const double s = f(c - h * xk[i]) + f(c + h * xk[i]);
    k += wk[i] * s;
    if (i % 2 == 1) g += wg[i / 2] * s;
  }
  return {k * h, g * h};
}

double adapt(const std::function<double(double)>& f, double a, double b, Estimate whole, double tol,
             int depth) {
  // A non-finite integrand never meets the tolerance: return it rather than bisect 2^40 times.
  const double error = std::abs(whole.kronrod - whole.gauss);
  if (error <= tol || !std::isfinite(error) || depth >= 40 || b - a <= 1e-15 * std::abs(b))
    return whole.kronrod;
  const double c = 0.5 * (a + b);
  const Estimate left = gk15(f, a, c), right = gk15(f, c, b);
  return adapt(f, a, c, left, 0.5 * tol, depth + 1) + adapt(f, c, b, right, 0.5 * tol, depth + 1);
}

} // namespace

double golden_max(const std::function<double(double)>& f, double a, double b) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - r * (b - a), x2 = a + r * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 200 && b - a > 1e-14 * (std::abs(a) + std::abs(b)) + 1e-300; ++it) {
    if (f1 >= f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - r * (b - a), f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + r * (b - a), f2 = f(x2);
    }
  }
  return f1 >= f2 ? x1 : x2;
}

double gauss_kronrod15(const std::function<double(double)>& f, double a, double b) {
  return gk15(f, a, b).kronrod;
}

double gauss_legendre7(const std::function<double(double)>& f, double a, double b) {
  return gk15(f, a, b).gauss;
}

double integrate(const std::function<double(double)>& f, double a, double b, double rel_tol,
                 double abs_tol) {
  if (b <= a) return 0.0;
  const std::array<double, 2> ends{a, b};
  return integrate_piecewise(f, ends, rel_tol, abs_tol);
}

double integrate_piecewise(const std::function<double(double)>& f, std::span<const double> points,
                           double rel_tol, double abs_tol) {
  if (points.size() < 2 || !(points.back() > points.front())) return 0.0;
  // First pass on at least 16 panels sets the tolerance, so a narrow feature is not missed; each
  // panel then gets a share of it proportional to its length.
  const std::size_t pieces = points.size() - 1;
  const std::size_t split = pieces >= 16 ? 1 : (16 + pieces - 1) / pieces;
  struct Panel {
    double a, b;
    Estimate e;
  };
  std::vector<Panel> panels;
  panels.reserve(pieces * split);
  double total_abs = 0.0;
  for (std::size_t i = 0; i < pieces; ++i) {
    const double lo = points[i], hi = points[i + 1];
    if (!(hi > lo)) continue;
    for (std::size_t k = 0; k < split; ++k) {
      const double a = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(split);
      const double b =
          k + 1 == split ? hi
                         : lo + (hi - lo) * static_cast<double>(k + 1) / static_cast<double>(split);
      panels.push_back({a, b, gk15(f, a, b)});
      total_abs += std::abs(panels.back().e.kronrod);
    }
  }
  const double length = points.back() - points.front();
  const double tol = std::max(abs_tol, rel_tol * total_abs);
  double sum = 0.0;
  for (const auto& p : panels) sum += adapt(f, p.a, p.b, p.e, tol * (p.b - p.a) / length, 0);
  return sum;
}

} // namespace shockfrac::waveform
