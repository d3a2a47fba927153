// case_report: derived quantities of physics.md 1.1-1.2 and the run's sizes.
#include "run/case_report.hpp"

#include "diagnostics/body_shadow.hpp"
#include "diagnostics/energy_budget.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/grid.hpp"
#include "run/memory_preflight.hpp"
#include "run/trace_report.hpp"
#include "solid/body_placement.hpp"
#include "solid/gmsh_io.hpp"
#include "solid/solid_model.hpp"
#include "waveform/acoustic_energy.hpp"
#include "waveform/features.hpp"
#include "waveform/waveform.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace shockfrac::run {

std::string case_report(const io::CaseOptions& c) {
  const MemoryEstimate need = estimate_memory(c); // before the solid mesh below is built
  std::string r = "# derived\n";
  for (const auto& line : trace_report(c)) r += line + "\n";
  if (c.has_fluid) {
    const auto& eos = c.fluid.eos;
    const double c0 = std::sqrt(eos.gamma * (c.fluid.ambient.p + eos.p_inf) / c.fluid.ambient.rho);
    r += fmt::format("water sound speed c0: {:.2f} m/s\n", c0);
    r += fmt::format("water impedance Z1: {:.5g} kg/(m2 s)\n", c.fluid.ambient.rho * c0);
    const fluid::Grid grid(c.geometry, c.fluid.grid);
    const auto n = grid.cells_per_axis();
    r += fmt::format("fluid cells: {} ({} x {} x {}), smallest spacing {:.4g} mm\n",
                     grid.interior_cells(), n[0], n[1], n[2], grid.min_width() * 1e3);
    r += fmt::format("fluid memory: {:.1f} MB ({:.0f} bytes per cell)\n",
                     fluid::estimated_bytes_per_cell(grid) * grid.interior_cells() / 1048576.0,
                     fluid::estimated_bytes_per_cell(grid));
    const double dt = c.fluid.cfl * grid.min_width() / (c0 * grid.dimensions());
    r += fmt::format(
        "fluid time step at rest (CFL {}): {:.4g} us, about {:.0f} steps to {:.4g} us\n",
        c.fluid.cfl, dt * 1e6, std::ceil(c.time.end / dt), c.time.end * 1e6);
    if (c.shock) {
      const waveform::Waveform w = waveform::make_waveform(c.shock->waveform);
      const waveform::WaveformFeatures f = waveform::features(w);
      r += fmt::format("incident wave: peak {:.3f} MPa, tensile peak {:.3f} MPa, rise {:.1f} ns, "
                       "duration {:.3g} us\n",
                       f.p_peak * 1e-6, f.p_min * 1e-6, f.t_r * 1e9, w.duration() * 1e6);
      // physics.md 6.3: a cut-off above the incident tension clips the free wave itself.
      const auto& cav = c.fluid.cavitation;
      const double p_abs = c.fluid.ambient.p + f.p_min;
      if (cav.model == fluid::CavitationModel::cutoff)
        r += fmt::format("cavitation cut-off at p_min {:.4g} MPa: {}\n", cav.p_min * 1e-6,
                         p_abs < cav.p_min ? "BELOW the incident wave's tension, which will be "
                                             "clipped in the free field"
                                           : "the free incident wave stays above it");
      if (c.solid && c.solid->body.shape == solid::BodyShape::cylinder &&
          solid::on_axis(c.solid->body)) {
        const waveform::Water water = fluid::ambient_water(c.fluid);
        const auto e =
            waveform::acoustic_energy(w, c.solid->body.diameter, c.shock->radial_profile, water);
        r += fmt::format("incident energy on the body's cross-section (Eq. 20): E_p {:.4g} mJ, "
                         "tensile phase {:.4g} mJ\n",
                         e.E_p * 1e3, e.E_p_tensile * 1e3);
      }
      r += fmt::format("pulse length c0 T: {:.3f} mm\n", c0 * w.duration() * 1e3);
      if (c.solid)
        r += fmt::format("front reaches x = 0 at: {:.3f} us\n", -c.shock->front / c0 * 1e6);
    }
  }
  if (c.solid) {
    const auto& m = c.solid->material;
    const double lambda = m.E * m.nu / ((1 + m.nu) * (1 - 2 * m.nu)), mu = m.E / (2 * (1 + m.nu));
    const double cl = std::sqrt((lambda + 2 * mu) / m.rho), ct = std::sqrt(mu / m.rho);
    r += fmt::format("solid C_L: {:.1f} m/s, C_T: {:.1f} m/s, bar speed: {:.1f} m/s\n", cl, ct,
                     std::sqrt(m.E / m.rho));
    r += fmt::format("solid impedance Z2: {:.5g} kg/(m2 s)\n", m.rho * cl);
    const solid::SolidModel model(*c.solid, c.geometry);
    double length = c.solid->body.length; // a Gmsh body: its extent along x
    if (c.solid->body.shape == solid::BodyShape::gmsh) {
      const auto [lo, hi] =
          std::minmax_element(model.mesh().nodes.begin(), model.mesh().nodes.end(),
                              [](const auto& a, const auto& b) { return a[0] < b[0]; });
      length = (*hi)[0] - (*lo)[0];
    }
    r += fmt::format("P-wave transit L / C_L: {:.3f} us\n", length / cl * 1e6);
    r += fmt::format("solid mesh: {} nodes, {} elements, smallest size {:.4g} mm, volume {:.5g} "
                     "mm3 (full body)\n",
                     model.nodes(), model.elements(), model.min_element_size() * 1e3,
                     model.volume() * 1e9);
    r += fmt::format("solid stable step: {:.4g} us (dt_safety {} x {:.4g} us)\n",
                     model.stable_dt() * 1e6, c.solid->dt_safety, model.critical_dt() * 1e6);
    if (c.solid->body.shape == solid::BodyShape::gmsh &&
        !solid::is_geometry_file(c.solid->body.file))
      r += "solid.h: not used (the .msh file brings its own mesh; a .geo is meshed at solid.h)\n";
    if (model.mesh().reoriented > 0)
      r += fmt::format("solid mesh: {} negatively oriented elements reoriented\n",
                       model.mesh().reoriented);
    if (c.has_fluid && c.shock &&
        (c.solid->body.shape == solid::BodyShape::gmsh || !solid::on_axis(c.solid->body))) {
      const double area = diagnostics::shadow_weighted_area(model.mesh(), c.shock->radial_profile);
      const auto e =
          diagnostics::energy_budget_over(waveform::make_waveform(c.shock->waveform), area,
                                          fluid::ambient_water(c.fluid), m.rho * cl, 0.0, 0.0);
      r += fmt::format("incident energy on the body's shadow (Eq. 20, {:.4g} mm2 weighted): E_p "
                       "{:.4g} mJ, tensile phase {:.4g} mJ\n",
                       area * 1e6, e.E_p * 1e3, e.E_p_tensile * 1e3);
    }
  }
  if (need.solid_elements > 0) // issue 16: the memory per element beside the fluid's per cell
    r += fmt::format("solid memory: {:.1f} MB ({:.0f} bytes per element, estimated)\n",
                     need.solid / 1048576.0, need.solid / double(need.solid_elements));
  r += memory_line(need) + "\n";
  if (const auto free = available_memory())
    r += fmt::format("memory available to this process: {:.0f} MB ({}){}\n",
                     free->bytes / 1048576.0, free->source,
                     need.case_bytes() > free->bytes ? ": run refuses this case without --force"
                                                     : "");
  return r;
}

} // namespace shockfrac::run
