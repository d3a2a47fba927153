// case_warnings: geometric and resolution sanity checks of a coupled or fluid case.
#include "run/case_warnings.hpp"

#include "run/trace_report.hpp"
#include "waveform/acoustic_energy.hpp"
#include "waveform/features.hpp"
#include "waveform/waveform.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace shockfrac::run {

std::vector<std::string> case_warnings(const io::CaseOptions& c) {
  std::vector<std::string> w = trace_warnings(c);
  if (!c.has_fluid) return w;
  const auto& g = c.fluid.grid;
  const auto& eos = c.fluid.eos;
  const double c0 =
      waveform::Water{eos.gamma, eos.p_inf, c.fluid.ambient.rho, c.fluid.ambient.p}.c0();
  const double radius = c.solid ? 0.5 * c.solid->body.diameter : 0.0;
  const double length = c.solid ? c.solid->body.length : 0.0;
  const bool radial = g.min.size() > 1; // the body spans [0, radius] across the axis
  if (c.solid && g.refine) {
    const bool inside = g.refine_min[0] <= 0.0 && g.refine_max[0] >= length &&
                        (!radial || g.refine_max[1] >= radius);
    if (!inside)
      w.push_back(fmt::format(
          "the body (x in [0, {:.4g}] mm{}) is not inside the refined box "
          "(fluid.grid.refine.min/max): its surface lies in stretched cells",
          length * 1e3, radial ? fmt::format(", r <= {:.4g} mm", radius * 1e3) : std::string()));
  }
  if (c.shock && c.fluid.initial.type == fluid::InitialType::incident_shock) {
    const waveform::Waveform wave = waveform::make_waveform(c.shock->waveform);
    const waveform::WaveformFeatures f = waveform::features(wave);
    const double tail = c.shock->front - c0 * wave.duration(); // x of the pulse's end at t = 0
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
  return w;
}

} // namespace shockfrac::run
