// CoupledModel: construction from a case, stepping, and the combined outputs and summary.
#include "run/coupled_model.hpp"

#include "core/error_exit.hpp"
#include "diagnostics/body_shadow.hpp"
#include "diagnostics/energy_budget.hpp"
#include "diagnostics/fluid_balance.hpp"
#include "fluid/initial_conditions.hpp"
#include "run/fluid_model.hpp"
#include "run/incident_waveform.hpp"
#include "run/solid_pieces.hpp"
#include "run/solid_run.hpp"
#include "run/stop_every_rank.hpp"
#include "solid/body_placement.hpp"
#include "waveform/features.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::run {
CoupledModel::CoupledModel(const io::CaseOptions& options, const solid::DamageHistory* carried)
    : options_(options), incident_(incident_waveform(options)),
      features_(incident_ ? std::optional(waveform::features(*incident_)) : std::nullopt),
      ranks_(distribute_fluid(options)),
      exchange_(ranks_.halo ? std::make_unique<CouplingRanks>(ranks_.halo->comm()) : nullptr),
      fluid_(options.fluid, fluid::incident_wave(options.fluid, options.shock, incident_),
             ranks_.box, ranks_.halo.get()),
      solid_(make_coupled_solid(
          options, carried, ranks_.halo && options.solid_ranks() == io::SolidRanks::partitioned)),
      integrator_(fluid_, solid_.stepped(), options.coupling, exchange_.get(), solid_.ranks.get()),
      fluid_initial_(diagnostics::fluid_energy(fluid_)),
      outflow_rate_(diagnostics::far_field_outflow(fluid_)) {
  const auto& f = options.fluid;
  hit_load_ = features_ ? 0.01 * features_->p_peak : 0.01 * (f.ambient.p - f.cavitation.p_min);
  if (const std::size_t n = solid_.whole_mesh().reoriented; n > 0)
    notices_.push_back({false, fmt::format("solid.body.file: {} of {} elements were negatively "
                                           "oriented and have been reoriented",
                                           n, solid_.whole_mesh().elements())});
}

// physics.md 6.3: the first clip is logged, saying whether it came in the free field before the
// stone was hit (the incident wave's own tension reaches p_min) or after.
void CoupledModel::watch_cavitation(bool hit_before) {
  if (!clip_noticed_ && options_.fluid.cavitation.model != fluid::CavitationModel::none &&
      cavitation_tally(fluid_, halo()).clipped_cell_stages > 0) {
    clip_noticed_ = true;
    if (hit_before)
      notices_.push_back({false, first_clip_text(fluid_,
                                                 fmt::format("after the stone was hit "
                                                             "(t = {:.4g} us)",
                                                             hit_time_ * 1e6),
                                                 halo())});
    else
      notices_.push_back(
          {true, first_clip_text(fluid_,
                                 fmt::format("in the free field before the stone is hit "
                                             "(no load on the body above {:.3g} MPa "
                                             "yet): the free incident wave reaches p_min",
                                             hit_load_ * 1e-6),
                                 halo())});
  }
  if (hit_time_ < 0) {
    double load = 0;
    for (const double p : integrator_.loads()) load = std::max(load, std::abs(p));
    if (partitioned()) load = halo()->comm().max(load); // each rank loads its piece's faces
    if (load > hit_load_) hit_time_ = integrator_.time();
  }
}

void CoupledModel::stop_every_rank() const {
  run::stop_every_rank(halo()->comm());
}

double CoupledModel::stable_dt() const {
  if (!halo()) return integrator_.stable_dt();
  double dt = 0;
  try {
    dt = integrator_.stable_dt();
  } catch (...) {
    stop_every_rank();
  }
  return halo()->comm().min(dt); // the solid is sub-cycled inside the global step
}

void CoupledModel::advance(double dt) {
  const std::size_t solid_steps = integrator_.solid_steps();
  const bool hit_before = hit_time_ >= 0;
  try {
    integrator_.step(dt);
  } catch (...) {
    if (!halo()) throw;
    stop_every_rank();
  }
  ++steps_;
  watch_cavitation(hit_before);
  // Trapezoid in time; on several ranks each box's share, summed in summarize().
  const auto rate = diagnostics::far_field_outflow(fluid_);
  outflow_.total += 0.5 * dt * (outflow_rate_.total + rate.total);
  outflow_.acoustic += 0.5 * dt * (outflow_rate_.acoustic + rate.acoustic);
  outflow_.mass += 0.5 * dt * (outflow_rate_.mass + rate.mass);
  outflow_rate_ = rate;
  cell_stages_ += static_cast<double>(fluid_.active_cells()) * fluid_.stages_per_step();
  // The elements this rank steps (partitioned: its piece, ghosts included): the per-core cost.
  const solid::SolidModel& stepped = solid_.stepped();
  element_steps_ += static_cast<double>(integrator_.solid_steps() - solid_steps) *
                    static_cast<double>(stepped.elements() - stepped.eroded_count());
}

std::vector<std::string> CoupledModel::history_columns() const {
  auto columns = fluid_history_columns();
  for (auto& c : solid_history_columns()) columns.push_back(c);
  columns.push_back("interface_faces");
  return columns;
}

std::vector<double> CoupledModel::history_values() const {
  auto values = fluid_history_values(fluid_, halo());
  for (double v : solid_history_values(solid_.history_row())) values.push_back(v);
  values.push_back(
      rank_sum(static_cast<double>(integrator_.intersector().interface_faces().size())));
  return values;
}

double CoupledModel::probe(std::string_view field, const std::array<double, 3>& x) const {
  const ProbeSample sample{field, x};
  return probes(std::span(&sample, 1))[0];
}

// The solid answers first (partitioned: rank 0's gathered body, its answers shared in one sum);
// the samples it has no value for go to the fluid in one collective.
std::vector<double> CoupledModel::probes(std::span<const ProbeSample> samples) const {
  const std::size_t n = samples.size();
  const solid::SolidModel* solid = solid_.current();
  std::vector<double> values(n, std::numeric_limits<double>::quiet_NaN());
  if (solid) // replicated: the same on every rank
    for (std::size_t i = 0; i < n; ++i)
      values[i] = solid_probe(*solid, samples[i].field, samples[i].x);
  if (partitioned()) { // per sample: whether rank 0 has no value, and its value
    std::vector<double> answers(2 * n, 0.0);
    for (std::size_t i = 0; solid && i < n; ++i) {
      if (std::isnan(values[i]))
        answers[2 * i] = 1.0;
      else
        answers[2 * i + 1] = values[i];
    }
    halo()->comm().sum(std::span<double>(answers));
    for (std::size_t i = 0; i < n; ++i)
      values[i] =
          answers[2 * i] != 0.0 ? std::numeric_limits<double>::quiet_NaN() : answers[2 * i + 1];
  }
  std::vector<ProbeSample> fluid_samples;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isnan(values[i])) fluid_samples.push_back(samples[i]);
  const std::vector<double> fluid = fluid_probes(fluid_, fluid_samples, halo());
  for (std::size_t i = 0, k = 0; i < n; ++i)
    if (std::isnan(values[i])) values[i] = fluid[k++];
  return values;
}

std::vector<WrittenField> CoupledModel::write_fields(const std::filesystem::path& dir,
                                                     int index) const {
  WrittenField fluid = write_fluid_fields(fluid_, dir, index, options_.output.fields, halo());
  if (partitioned()) // a piece per rank (design.md 6)
    return {fluid, write_solid_pieces(*solid_.distributed, dir, index, options_.output.fields)};
  if (halo() && !halo()->comm().root()) // replicated: rank 0 writes the whole solid
    return {fluid, {"solid", fmt::format("solid_{:04d}.vtu", index)}};
  return {fluid, write_solid_fields(*solid_.current(), dir, index, options_.output.fields)};
}

void CoupledModel::summarize(nlohmann::json& s) const {
  s["fluid"] = fluid_summary(fluid_, halo());
  s["time"]["dt_fluid"] = summary_dt([&] { return stable_dt(); });
  if (options_.fluid.cavitation.model == fluid::CavitationModel::cutoff)
    s["fluid"]["cavitation"]["wall_star_clips"] =
        std::size_t(rank_sum(double(integrator_.fluxes().star_clips())));
  // Partitioned: rank 0 holds the gathered body and writes the summary; the other ranks take
  // part in the reductions below only.
  const solid::SolidModel* whole = solid_.current();
  const diagnostics::SolidSummary solid =
      whole ? summarize_solid(*whole, s) : diagnostics::SolidSummary{};
  s["coupling"] = {
      {"interface_faces",
       std::size_t(rank_sum(double(integrator_.intersector().interface_faces().size())))},
      {"solid_substeps", integrator_.last_substeps()},
      {"solid_steps", integrator_.solid_steps()}};
  if (incident_) {
    const waveform::Water water = fluid::ambient_water(options_.fluid);
    const solid::ElasticMaterial& m = options_.solid->material;
    // Eq. 20 over the body's own shadow: the closed form for the cylinder, the mesh's otherwise.
    const auto& body = options_.solid->body;
    const double area = body.shape == solid::BodyShape::cylinder && solid::on_axis(body)
                            ? waveform::weighted_area(body.diameter, options_.shock->radial_profile)
                            : diagnostics::shadow_weighted_area(solid_.whole_mesh(),
                                                                options_.shock->radial_profile);
    const auto b =
        diagnostics::energy_budget_over(*incident_, area, water, m.rho * m.C_L(),
                                        solid.fracture.area, options_.solid->surface_energy);
    const waveform::WaveformFeatures& incident = *features_;
    s["shock"] = {{"p_max", incident.p_peak}, {"p_min", incident.p_min}, {"t_r", incident.t_r}};
    // E_T, E_fr, efficiency: measured (summarize_solid); the acoustic E_T stays as the estimate.
    s["energy"]["E_p"] = b.E_p;
    s["energy"]["E_p_tensile"] = b.E_p_tensile;
    s["energy"]["E_T_estimate"] = b.E_T;
  }
  // The fluid's own balance (physics.md 6.2): reported, not asserted (module header of
  // diagnostics/fluid_balance.hpp).
  diagnostics::FluidEnergy now = diagnostics::fluid_energy(fluid_), initial = fluid_initial_,
                           outflow = outflow_;
  double cutoff_added = fluid_.cavitation().energy_added;
  if (halo()) { // the boxes' shares
    std::array<double, 10> v{now.total,        now.acoustic, now.mass,      initial.total,
                             initial.acoustic, initial.mass, outflow.total, outflow.acoustic,
                             outflow.mass,     cutoff_added};
    halo()->comm().sum(std::span<double>(v));
    now = {v[0], v[1], v[2]}, initial = {v[3], v[4], v[5]}, outflow = {v[6], v[7], v[8]};
    cutoff_added = v[9];
  }
  const solid::EnergyBalance energy = whole ? whole->energy_balance() : solid::EnergyBalance{};
  const double W = energy.W_in, W_max = energy.W_in_max;
  // The scale of the fluid's energy flows: the initial disturbance, what crossed the far field,
  // the work on the solid (the largest).
  const double scale = std::max({initial.acoustic, std::abs(outflow.acoustic), W_max});
  auto balance = [&](double change, double out, double source) {
    const double r = change + out + W - source;
    return nlohmann::json{{"change", change}, {"far_field_out", out},
                          {"W_in", W},        {"source", source},
                          {"residual", r},    {"relative", scale > 0 ? r / scale : 0.0}};
  };
  const double h0 = diagnostics::ambient_enthalpy(fluid_);
  const double mass_change = now.mass - initial.mass;
  nlohmann::json& fb = s["energy"]["fluid_balance"];
  fb = {{"total", balance(now.total - initial.total - h0 * mass_change,
                          outflow.total - h0 * outflow.mass, cutoff_added)},
        {"acoustic", balance(now.acoustic - initial.acoustic, outflow.acoustic, 0.0)},
        {"scale", scale}};
  fb["acoustic"]["initial"] = initial.acoustic;
  fb["mass"] = {{"change", mass_change},
                {"far_field_out", outflow.mass},
                {"residual", mass_change + outflow.mass},
                {"relative", initial.mass > 0 ? (mass_change + outflow.mass) / initial.mass : 0.0}};
  if (halo()) { // the driver adds these to its performance block
    const FluidHalo& h = *halo();
    const par::Communicator& comm = h.comm();
    const double steps = std::max(1.0, double(steps_));
    s["performance"] = {
        {"ranks", comm.size()},
        {"halo_s", comm.max(h.seconds())},
        {"halo_wait_s", comm.max(h.wait_seconds())},
        {"halo_bytes_per_rank_step", comm.max(h.bytes_sent()) / steps},
        {"load_exchange_s", comm.max(exchange_->exchange_seconds())},
        {"load_exchange_bytes_per_rank_step", comm.max(exchange_->bytes_sent()) / steps},
        {"classify_exchange_s", comm.max(exchange_->min_seconds())}};
    if (partitioned()) {
      const CoupledSolidRanks& r = *solid_.ranks;
      s["performance"]["solid_exchange_s"] = comm.max(solid_.distributed->exchange_seconds());
      s["performance"]["surface_gather_s"] = comm.max(r.gather_seconds());
      s["performance"]["surface_gather_bytes_per_rank_step"] = comm.max(r.bytes_sent()) / steps;
      const nlohmann::json partition = solid_.distributed->partition_summary();
      if (whole) s["solid"]["partition"] = partition;
    }
  }
}

std::optional<solid::DamageHistory> CoupledModel::damage_history() const {
  const solid::SolidModel* whole = solid_.current();
  if (!whole) return std::nullopt; // partitioned (single shots only): not rank 0
  return whole->damage_history();
}

TimeShares CoupledModel::time_shares() const {
  const auto& t = integrator_.times();
  return {t.fluid, t.solid, t.intersector, t.load_transfer};
}

} // namespace shockfrac::run
