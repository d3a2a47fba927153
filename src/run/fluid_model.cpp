// FluidModel and the fluid output helpers.
#include "run/fluid_model.hpp"

#include "fluid/initial_conditions.hpp"
#include "io/vtk.hpp"
#include "run/field_selection.hpp"
#include "run/incident_waveform.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::run {

double fluid_probe(const fluid::FluidSolver& solver, std::string_view field,
                   const std::array<double, 3>& x) {
  const fluid::Primitive q = solver.sample(x);
  if (field == "rho") return q.rho;
  if (field == "u") return q.u;
  if (field == "v") return q.v;
  if (field == "w") return q.w;
  if (field == "p") return q.p;
  return std::numeric_limits<double>::quiet_NaN();
}

WrittenField write_fluid_fields(const fluid::FluidSolver& solver, const std::filesystem::path& dir,
                                int index, const std::vector<std::string>& only) {
  fluid::CellFields f;
  solver.cell_fields(f);
  std::vector<double> active(f.active.begin(), f.active.end());
  const std::vector<io::VtkField> fields =
      selected_fields({{"p", 1, f.p},
                       {"rho", 1, f.rho},
                       {"velocity", 3, f.velocity, {"x", "y", "z"}},
                       {"active", 1, active}},
                      only);
  const std::string name = fmt::format("fluid_{:04d}.vtr", index);
  io::write_vtr(dir / name, solver.node_coordinates(0), solver.node_coordinates(1),
                solver.node_coordinates(2), fields, solver.time());
  return {"fluid", name};
}

std::vector<std::string> fluid_history_columns() {
  return {"fluid_mass", "fluid_energy",        "max_overpressure",
          "max_speed",  "clipped_cell_stages", "cavitation_energy"};
}

std::vector<double> fluid_history_values(const fluid::FluidSolver& solver) {
  const fluid::Totals t = solver.totals();
  const fluid::CavitationTally& c = solver.cavitation();
  return {t.mass,        t.energy, t.max_overpressure, t.max_speed, double(c.clipped_cell_stages),
          c.energy_added};
}

namespace {

// physics.md 6.3: the cut-off's parameters and tally (energy in J, full domain like the totals).
nlohmann::json cavitation_summary(const fluid::FluidSolver& solver) {
  const fluid::CavitationOptions& o = solver.options().cavitation;
  if (o.model == fluid::CavitationModel::none) return {{"model", "none"}};
  const fluid::CavitationTally& c = solver.cavitation();
  const bool clipped = c.clipped_cell_stages > 0;
  nlohmann::json first_x = nullptr;
  if (clipped) first_x = c.first_clip_position;
  return {{"model", "cutoff"},
          {"p_min", o.p_min},
          {"clipped_cell_stages", c.clipped_cell_stages},
          {"energy_added", c.energy_added},
          {"first_clip_time", clipped ? nlohmann::json(c.first_clip_time) : nlohmann::json()},
          {"first_clip_position", first_x}};
}

} // namespace

nlohmann::json fluid_summary(const fluid::FluidSolver& solver) {
  return {{"cells", solver.cells()},
          {"active_cells", solver.active_cells()},
          {"memory_mb", solver.memory_bytes() / 1048576.0},
          {"min_spacing", solver.grid().min_width()},
          {"cavitation", cavitation_summary(solver)}};
}

std::string first_clip_text(const fluid::FluidSolver& solver, std::string_view context) {
  const fluid::CavitationTally& c = solver.cavitation();
  if (c.clipped_cell_stages == 0) return {};
  const auto& x = c.first_clip_position;
  return fmt::format("cavitation cut-off: first clip (p < p_min = {:.4g} MPa) at t = {:.4g} us "
                     "near x = ({:.4g}, {:.4g}, {:.4g}) mm, {}",
                     solver.options().cavitation.p_min * 1e-6, c.first_clip_time * 1e6, x[0] * 1e3,
                     x[1] * 1e3, x[2] * 1e3, context);
}

FluidModel::FluidModel(const io::CaseOptions& options)
    : solver_(options.fluid,
              fluid::incident_wave(options.fluid, options.shock, incident_waveform(options))),
      vtk_fields_(options.output.fields) {}

void FluidModel::advance(double dt) {
  const auto start = std::chrono::steady_clock::now();
  solver_.advance(dt);
  fluid_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  cell_stages_ += static_cast<double>(solver_.active_cells()) * solver_.stages_per_step();
  last_dt_ = dt;
  min_dt_ = min_dt_ > 0 ? std::min(min_dt_, dt) : dt;
  if (!clip_noticed_ && solver_.cavitation().clipped_cell_stages > 0) {
    clip_noticed_ = true;
    notices_.push_back(
        {true, first_clip_text(solver_, "in the free field (a fluid-only run has no body)")});
  }
}

void FluidModel::summarize(nlohmann::json& summary) const {
  summary["fluid"] = fluid_summary(solver_);
  summary["time"]["dt_fluid"] = solver_.stable_dt();
  summary["time"]["dt_fluid_min"] = min_dt_;
}

} // namespace shockfrac::run
