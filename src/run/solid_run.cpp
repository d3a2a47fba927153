// run::SolidRun and the solid output helpers.
#include "run/solid_run.hpp"

#include "diagnostics/solid_diagnostics.hpp"
#include "io/vtk.hpp"
#include "run/field_selection.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::run {
namespace {

nlohmann::json position(const Vec3& x) {
  return {x[0], x[1], x[2]};
}

template <class T>
nlohmann::json optional_json(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

bool is_solid_field(std::string_view f) {
  for (const char* name : {"ux", "uy", "uz", "sigma_xx", "sigma_yy", "sigma_zz", "sigma_xy",
                           "sigma_tt", "sigma1", "D"})
    if (f == name) return true;
  return false;
}

// Where the first crack could almost equally have formed (null without fracture).
nlohmann::json critical_zone_json(const std::optional<solid::CriticalZone>& z) {
  if (!z) return nullptr;
  return {{"damage_fraction", solid::CriticalZone::fraction},
          {"elements", z->elements},
          {"min", position(z->min)},
          {"max", position(z->max)}};
}

nlohmann::json crack_json(const std::optional<diagnostics::CrackExtent>& c) {
  if (!c) return nullptr;
  return {{"elements", c->elements},
          {"volume", c->volume},
          {"x_mean", c->x_mean},
          {"x_min", c->x_min},
          {"x_max", c->x_max}};
}

} // namespace

double solid_probe(const solid::SolidModel& model, std::string_view field,
                   const std::array<double, 3>& x) {
  if (!is_solid_field(field)) return std::numeric_limits<double>::quiet_NaN();
  return model.sample(field, {x[0], x[1], x[2]});
}

SolidVtkFields solid_vtk_fields(const solid::SolidFields& f, Geometry geometry,
                                const std::vector<std::string>& only) {
  // Axisymmetric meshes live in the (x, r) plane: the stress is (xx, rr, tt, xr).
  const bool axi = geometry == Geometry::axisymmetric;
  const std::vector<std::string> xyz =
      axi ? std::vector<std::string>{"x", "r", "unused"} : std::vector<std::string>{"x", "y", "z"};
  const std::vector<std::string> stress =
      axi ? std::vector<std::string>{"xx", "rr", "tt", "xr", "unused", "unused"}
          : std::vector<std::string>{"xx", "yy", "zz", "xy", "yz", "xz"};
  const std::vector<io::VtkField> points{{"displacement", 3, f.displacement, xyz},
                                         {"velocity", 3, f.velocity, xyz}};
  std::vector<io::VtkField> cells{{"stress", 6, f.stress, stress},
                                  {"sigma1", 1, f.sigma1},
                                  {"D", 1, f.damage},
                                  {"eroded", 1, f.eroded}};
  if (!f.strength.empty()) cells.push_back({"sigma_star", 1, f.strength}); // physics.md 6.5
  return {selected_fields(points, only), selected_fields(cells, only)};
}

void write_solid_vtu(const solid::SolidFields& f, Geometry geometry, double time,
                     const std::filesystem::path& path, const std::vector<std::string>& only) {
  const SolidVtkFields v = solid_vtk_fields(f, geometry, only);
  io::write_vtu(path, {f.points, f.connectivity, f.offsets, f.types}, v.points, v.cells, time);
}

WrittenField write_solid_fields(const solid::SolidModel& model, const std::filesystem::path& dir,
                                int index, const std::vector<std::string>& only) {
  const std::string name = fmt::format("solid_{:04d}.vtu", index);
  write_solid_vtu(model.fields(), model.geometry(), model.time(), dir / name, only);
  return {"solid", name};
}

std::vector<std::string> solid_history_columns() {
  return {"kinetic_energy",
          "strain_energy",
          "D_avg",
          "sigma1_max",
          "eroded",
          "W_in",
          "E_k",
          "E_s",
          "E_d",
          "E_er",
          "E_q"};
}

SolidHistoryRow solid_history_row(const solid::SolidModel& model) {
  return {model.kinetic_energy(),
          model.strain_energy(),
          diagnostics::damage_average(model),
          model.max_sigma1().value,
          static_cast<double>(model.eroded_count()),
          model.energy_balance()}; // physics.md 6.2, one solid step behind
}

std::vector<double> solid_history_values(const SolidHistoryRow& row) {
  const solid::EnergyBalance& e = row.balance;
  return {row.kinetic, row.strain, row.D_avg, row.sigma1_max, row.eroded, e.W_in,
          e.E_k,       e.E_s,      e.E_d,     e.E_er,         e.E_q};
}

diagnostics::SolidSummary summarize_solid(const solid::SolidModel& model, nlohmann::json& s) {
  const diagnostics::SolidSummary d = diagnostics::summarize(model);
  s["solid"] = {{"nodes", model.nodes()},
                {"elements", model.elements()},
                {"volume", model.volume()},
                {"min_element_size", model.min_element_size()}};
  s["time"]["dt_solid"] = model.stable_dt();
  s["damage"] = {{"D_avg", d.D_avg}, {"D_max", d.D_max}};
  if (const auto strength = model.strengths(); !strength.empty()) { // physics.md 6.5
    std::vector<double> sorted(strength.begin(), strength.end());
    std::sort(sorted.begin(), sorted.end());
    const auto& sc = model.options().damage.scatter;
    s["damage"]["sigma_star"] = {{"distribution", "weibull"},
                                 {"median", model.options().damage.sigma_star},
                                 {"modulus", sc.modulus},
                                 {"correlation_length", sc.correlation_length},
                                 {"seed", sc.seed},
                                 {"sample_min", sorted.front()},
                                 {"sample_median", sorted[sorted.size() / 2]},
                                 {"sample_max", sorted.back()}};
  }
  s["stress"]["sigma_max"] = {{"value", d.sigma_max.value},
                              {"position", position(d.sigma_max.position)},
                              {"time", d.sigma_max.time}};
  if (const auto& b = d.sigma_max_before_fracture)
    s["stress"]["sigma_max_before_fracture"] = {
        {"value", b->value}, {"position", position(b->position)}, {"time", b->time}};
  const auto& f = d.fracture;
  s["fracture"] = {{"occurred", f.occurred},
                   {"first_time", optional_json(f.first_time)},
                   {"first_position", optional_json(f.first_position)},
                   {"location_x", optional_json(f.location_x)},
                   {"critical_zone", critical_zone_json(f.critical_zone)},
                   {"eroded", f.eroded},
                   {"eroded_volume", f.eroded_volume},
                   {"cracks", f.cracks},
                   {"largest_crack", crack_json(f.largest_crack)},
                   {"area", f.area}};
  // physics.md 6.2: the measured budget; E_T is the work the load did on the body.
  const solid::EnergyBalance e = model.energy_balance();
  auto& energy = s["energy"];
  energy["W_in"] = e.W_in;
  energy["E_k"] = e.E_k;
  energy["E_s"] = e.E_s;
  energy["E_d"] = e.E_d;
  energy["E_er"] = e.E_er;
  energy["E_q"] = e.E_q;
  energy["E_0"] = e.E_0;
  energy["budget_time"] = e.time;
  energy["W_in_max"] = e.W_in_max;
  energy["residual"] = e.residual();
  energy["closure"] = e.W_in_max > 0 ? e.residual_max / e.W_in_max : 0.0;
  energy["E_T"] = e.W_in;
  energy["E_fr"] = f.area * model.options().surface_energy;
  energy["efficiency"] = e.W_in > 0 ? f.area * model.options().surface_energy / e.W_in : 0.0;
  return d;
}

solid::SolidModel make_solid(const io::CaseOptions& options, const solid::DamageHistory* carried) {
  solid::SolidModel model(*options.solid, options.geometry);
  if (carried) model.inherit_damage(*carried);
  return model;
}

SolidRun::SolidRun(const io::CaseOptions& options, const solid::DamageHistory* carried)
    : model_(make_solid(options, carried)), load_(waveform::make_waveform(options.load.waveform)),
      faces_(options.load.faces), vtk_fields_(options.output.fields) {}

void SolidRun::advance(double dt) {
  const auto start = std::chrono::steady_clock::now();
  model_.set_uniform_pressure(faces_, load_.pressure(model_.time()));
  model_.step(dt);
  solid_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  element_steps_ += static_cast<double>(model_.elements() - model_.eroded_count());
}

void SolidRun::summarize(nlohmann::json& summary) const {
  summarize_solid(model_, summary);
}

} // namespace shockfrac::run
