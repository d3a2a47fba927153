// case_warnings: geometric and resolution sanity checks of a coupled or fluid case.
#include "run/case_warnings.hpp"

#include "core/error.hpp"
#include "run/trace_report.hpp"
#include "waveform/acoustic_energy.hpp"
#include "waveform/features.hpp"
#include "waveform/waveform.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <optional>

namespace shockfrac::run {

std::vector<std::string> case_warnings(const io::CaseOptions& c) {
  std::vector<std::string> w = trace_warnings(c);
  if (!c.has_fluid) return w;
  const auto& g = c.fluid.grid;
  const double c0 = fluid::ambient_water(c.fluid).c0();
  const double radius = c.solid ? 0.5 * c.solid->body.diameter : 0.0;
  const double length = c.solid ? c.solid->body.length : 0.0;
  const bool radial = g.min.size() > 1; // the body spans [0, radius] across the axis
  // The body's extent is known here for the cylinder only (a Gmsh body's is in its file).
  const bool cylinder = c.solid && c.solid->body.shape == solid::BodyShape::cylinder;
  if (cylinder && g.refine) {
    const bool inside = g.refine_min[0] <= 0.0 && g.refine_max[0] >= length &&
                        (!radial || g.refine_max[1] >= radius);
    if (!inside)
      w.push_back(fmt::format(
          "the body (x in [0, {:.4g}] mm{}) is not inside the refined box "
          "(fluid.grid.refine.min/max): its surface lies in stretched cells",
          length * 1e3, radial ? fmt::format(", r <= {:.4g} mm", radius * 1e3) : std::string()));
  }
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
      double gap = g.max[0] - length;
      if (radial) gap = std::min(gap, g.max[1] - radius);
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
  if (cylinder && (length > 0.1 || length < 0.2e-3 || radius > 0.05 || radius < 0.1e-3))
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
  const bool radial = g.min.size() > 1;
  const double length = c.solid ? c.solid->body.length : 0.0;
  const double radius = c.solid ? 0.5 * c.solid->body.diameter : 0.0;
  if (c.solid && c.solid->body.shape == solid::BodyShape::cylinder) {
    const bool inside = g.min[0] < 0.0 && g.max[0] > length && (!radial || g.max[1] > radius) &&
                        (g.min.size() < 3 || g.max[2] > radius);
    if (!inside)
      e.push_back(fmt::format(
          "the body (x in [0, {:.4g}] mm{}) does not fit in the fluid grid (fluid.grid.min/max: x "
          "from {:.4g} to {:.4g} mm{}): enlarge the grid or shrink solid.body",
          length * 1e3, radial ? fmt::format(", r <= {:.4g} mm", radius * 1e3) : std::string(),
          g.min[0] * 1e3, g.max[0] * 1e3,
          radial ? fmt::format(", r up to {:.4g} mm", g.max[1] * 1e3) : std::string()));
  }
  if (c.shock && c.fluid.initial.type == fluid::InitialType::incident_shock) {
    const double front = c.shock->front;
    if (front <= g.min[0] || front >= g.max[0])
      e.push_back(fmt::format("shock.front = {:.4g} mm is outside the fluid grid (x from {:.4g} "
                              "to {:.4g} mm)",
                              front * 1e3, g.min[0] * 1e3, g.max[0] * 1e3));
    else if (c.solid && front > 0.0)
      e.push_back(fmt::format("shock.front = {:.4g} mm lies inside or past the body (x in [0, "
                              "{:.4g}] mm): the incident wave starts in the water before the "
                              "proximal face; use a front < 0",
                              front * 1e3, length * 1e3));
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
