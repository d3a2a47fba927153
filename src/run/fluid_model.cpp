// FluidModel and the fluid output helpers.
#include "run/fluid_model.hpp"

#include "io/vtk.hpp"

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
                                int index) {
  fluid::CellFields f;
  solver.cell_fields(f);
  std::vector<double> active(f.active.begin(), f.active.end());
  const std::vector<io::VtkField> fields{
      {"p", 1, f.p}, {"rho", 1, f.rho}, {"velocity", 3, f.velocity}, {"active", 1, active}};
  const std::string name = fmt::format("fluid_{:04d}.vtr", index);
  io::write_vtr(dir / name, solver.node_coordinates(0), solver.node_coordinates(1),
                solver.node_coordinates(2), fields);
  return {"fluid", name};
}

std::vector<std::string> fluid_history_columns() {
  return {"fluid_mass", "fluid_energy", "max_overpressure", "max_speed"};
}

std::vector<double> fluid_history_values(const fluid::FluidSolver& solver) {
  const fluid::Totals t = solver.totals();
  return {t.mass, t.energy, t.max_overpressure, t.max_speed};
}

nlohmann::json fluid_summary(const fluid::FluidSolver& solver) {
  return {{"cells", solver.cells()},
          {"active_cells", solver.active_cells()},
          {"memory_mb", solver.memory_bytes() / 1048576.0},
          {"min_spacing", solver.grid().min_width()}};
}

FluidModel::FluidModel(const io::CaseOptions& options) : solver_(options.fluid, options.shock) {}

void FluidModel::advance(double dt) {
  const auto start = std::chrono::steady_clock::now();
  solver_.advance(dt);
  fluid_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  cell_stages_ += static_cast<double>(solver_.active_cells()) * solver_.stages_per_step();
  last_dt_ = dt;
  min_dt_ = min_dt_ > 0 ? std::min(min_dt_, dt) : dt;
}

void FluidModel::summarize(nlohmann::json& summary) const {
  summary["fluid"] = fluid_summary(solver_);
  summary["time"]["dt_fluid"] = solver_.stable_dt();
  summary["time"]["dt_fluid_min"] = min_dt_;
}

} // namespace shockfrac::run
