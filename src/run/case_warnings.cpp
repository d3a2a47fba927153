// case_warnings: geometric and resolution sanity checks of a coupled or fluid case.
#include "run/case_warnings.hpp"

#include "core/error.hpp"
#include "run/trace_report.hpp"
#include "solid/body_placement.hpp"
#include "waveform/acoustic_energy.hpp"
#include "waveform/features.hpp"
#include "waveform/waveform.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <optional>

namespace shockfrac::run {
namespace {

// Whether box b lies in [lo, hi] on the grid's axes: on the lower side of the axis or a symmetry
// plane (where the body is cut) it may touch, elsewhere `strict` asks for room.
bool inside(const solid::Box3& b, const std::vector<double>& lo, const std::vector<double>& hi,
            const io::CaseOptions& c, bool strict) {
  for (std::size_t a = 0; a < lo.size(); ++a) {
    const bool cut = lower_side_is_symmetry(c.geometry, c.fluid.grid.symmetry, int(a));
    const bool low_ok = cut ? b.lo[a] >= lo[a] : (strict ? b.lo[a] > lo[a] : b.lo[a] >= lo[a]);
    const bool high_ok = strict ? b.hi[a] < hi[a] : b.hi[a] <= hi[a];
    if (!low_ok || !high_ok) return false;
  }
  return true;
}

// "x in [0, 10.34] mm, r <= 4.715 mm" (axisymmetric) or the box per axis (3d).
std::string extent_text(const solid::Box3& b, Geometry g) {
  if (g != Geometry::three_d)
    return fmt::format("x in [{:.4g}, {:.4g}] mm, r <= {:.4g} mm", b.lo[0] * 1e3, b.hi[0] * 1e3,
                       b.hi[1] * 1e3);
  return fmt::format("x in [{:.4g}, {:.4g}], y in [{:.4g}, {:.4g}], z in [{:.4g}, {:.4g}] mm",
                     b.lo[0] * 1e3, b.hi[0] * 1e3, b.lo[1] * 1e3, b.hi[1] * 1e3, b.lo[2] * 1e3,
                     b.hi[2] * 1e3);
}

std::string bounds_text(const std::vector<double>& lo, const std::vector<double>& hi) {
  std::string s;
  const char* names[] = {"x", "y", "z"};
  for (std::size_t a = 0; a < lo.size(); ++a)
    s += fmt::format("{}{} in [{:.4g}, {:.4g}]", a ? ", " : "", names[a], lo[a] * 1e3, hi[a] * 1e3);
  return s + " mm";
}

} // namespace

std::vector<std::string> case_warnings(const io::CaseOptions& c) {
  std::vector<std::string> w = trace_warnings(c);
  if (!c.has_fluid) return w;
  const auto& g = c.fluid.grid;
  const double c0 = fluid::ambient_water(c.fluid).c0();
  const std::optional<solid::Box3> body =
      c.solid ? std::optional(solid::body_box(c.solid->body, c.geometry)) : std::nullopt;
  const double length = body ? body->hi[0] - body->lo[0] : 0.0;
  const double radius =
      body ? 0.5 * std::max(body->hi[1] - body->lo[1], c.geometry == Geometry::three_d
                                                           ? body->hi[2] - body->lo[2]
                                                           : 2.0 * body->hi[1])
           : 0.0;
  const bool radial = g.min.size() > 1;
  // A placed body out of the refined box is refused (case_errors); a centred one is warned of.
  if (body && g.refine && !c.solid->body.placed() &&
      !inside(*body, g.refine_min, g.refine_max, c, false))
    w.push_back(fmt::format("the body ({}) is not inside the refined box "
                            "(fluid.grid.refine.min/max): its surface lies in stretched cells",
                            extent_text(*body, c.geometry)));
  // The incident wave, built (and a trace read) once for every check below.
  const std::optional<waveform::Waveform> wave =
      c.shock ? std::optional(waveform::make_waveform(c.shock->waveform)) : std::nullopt;
  const std::optional<waveform::WaveformFeatures> incident =
      wave ? std::optional(waveform::features(*wave)) : std::nullopt;
  if (wave && c.fluid.initial.type == fluid::InitialType::incident_shock) {
    const waveform::WaveformFeatures& f = *incident;
    const double tail = c.shock->front - c0 * wave->duration(); // x of the pulse's end at t = 0
    const double box_lo = g.refine ? g.refine_min[0] : g.min[0];
    if (tail < box_lo)
      w.push_back(fmt::format("the initial pulse reaches back to x = {:.4g} mm, beyond the {} at "
                              "{:.4g} mm (fluid.grid.{}): its tail starts on stretched cells or "
                              "is cut; move shock.front or extend the box",
                              tail * 1e3, g.refine ? "refined box" : "grid", box_lo * 1e3,
                              g.refine ? "refine.min" : "min"));
    const double cells_per_rise = c0 * f.t_r / g.h;
    if (cells_per_rise < 2.0)
      w.push_back(fmt::format("fluid.grid.h = {:.4g} mm resolves the rise of the incident wave "
                              "(c0 t_r = {:.4g} mm) with {:.2g} cells, fewer than 2: the peak "
                              "arrives flattened; use h <= {:.3g} mm",
                              g.h * 1e3, c0 * f.t_r * 1e3, cells_per_rise, 0.5 * c0 * f.t_r * 1e3));
    if (c.solid && c.fluid.boundary.far_field == fluid::FarField::outflow) {
      // A wave leaving the body when the front hits it returns from the nearest far side (the
      // zero-gradient outflow reflects oblique waves; the non-reflecting default 2.4e-5 of a
      // normal one).
      const double hit = -c.shock->front / c0;
      double gap = g.max[0] - body->hi[0];
      if (radial) gap = std::min(gap, g.max[1] - body->hi[1]);
      const double back = hit + 2.0 * gap / c0;
      if (back < c.time.end)
        w.push_back(fmt::format("waves reflected by the outflow far field {:.4g} mm from the body "
                                "(fluid.grid.max) can reach it at {:.3g} us, before time.end = "
                                "{:.3g} us; fluid.boundary.far_field: non_reflecting reflects less",
                                gap * 1e3, back * 1e6, c.time.end * 1e6));
    }
  }
  if (incident) {
    // Lithotripter and shock-tube pulses at the stone: peaks of about 5 to 150 MPa.
    const double peak = incident->p_peak;
    if (peak > 300e6 || peak < 1e6)
      w.push_back(fmt::format("the incident peak {:.4g} MPa (shock.waveform) is far outside the "
                              "range of lithotripter pulses (about 5-150 MPa): check its unit "
                              "or scale",
                              peak * 1e-6));
  }
  if (body && (length > 0.1 || length < 0.2e-3 || radius > 0.05 || radius < 0.1e-3))
    w.push_back(fmt::format("the body (length {:.4g} mm, diameter {:.4g} mm; solid.body) is far "
                            "outside the size of kidney stones and specimens (about 1-30 mm): "
                            "check its unit",
                            length * 1e3, 2 * radius * 1e3));
  return w;
}

std::vector<std::string> case_errors(const io::CaseOptions& c) {
  std::vector<std::string> e;
  if (!c.has_fluid) return e;
  const auto& g = c.fluid.grid;
  std::optional<solid::Box3> body;
  if (c.solid) try {
      body = solid::body_box(c.solid->body, c.geometry);
    } catch (const InputError& x) {
      e.push_back(x.what());
    }
  if (body && !inside(*body, g.min, g.max, c, true))
    e.push_back(fmt::format("the body ({}) does not fit in the fluid grid (fluid.grid.min/max: "
                            "{}): enlarge the grid or shrink solid.body",
                            extent_text(*body, c.geometry), bounds_text(g.min, g.max)));
  if (body && g.refine && c.solid->body.placed() &&
      !inside(*body, g.refine_min, g.refine_max, c, false))
    e.push_back(fmt::format("the placed body ({}; solid.body.offset, solid.body.rotate) leaves "
                            "the refined box (fluid.grid.refine.min/max: {}): move it or "
                            "enlarge the box",
                            extent_text(*body, c.geometry),
                            bounds_text(g.refine_min, g.refine_max)));
  const double body_front = body ? body->lo[0] : 0.0;
  if (c.shock && c.fluid.initial.type == fluid::InitialType::incident_shock) {
    const double front = c.shock->front;
    if (front <= g.min[0] || front >= g.max[0])
      e.push_back(fmt::format("shock.front = {:.4g} mm is outside the fluid grid (x from {:.4g} "
                              "to {:.4g} mm)",
                              front * 1e3, g.min[0] * 1e3, g.max[0] * 1e3));
    else if (body && front > body->lo[0])
      e.push_back(fmt::format("shock.front = {:.4g} mm lies inside or past the body (x from "
                              "{:.4g} mm): the incident wave starts in the water before the "
                              "proximal face; use a front < 0",
                              front * 1e3, body_front * 1e3));
  }
  return e;
}

void refuse_impossible_case(const io::CaseOptions& c) {
  const auto errors = case_errors(c);
  if (errors.empty()) return;
  std::string text = fmt::format("case '{}' cannot run:", c.name);
  for (const auto& s : errors) text += "\n  " + s;
  throw InputError(text);
}

} // namespace shockfrac::run
