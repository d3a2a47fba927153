// FluidModel and the fluid output helpers.
#include "run/fluid_model.hpp"

#include "core/error_exit.hpp"
#include "fluid/initial_conditions.hpp"
#include "io/vtk.hpp"
#include "run/field_selection.hpp"
#include "run/fluid_partition.hpp"
#include "run/incident_waveform.hpp"
#include "run/stop_every_rank.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::run {

FluidRanks distribute_fluid(const io::CaseOptions& options) {
  const par::Communicator& world = par::Communicator::world();
  if (world.size() == 1) return {};
  const FluidPartition partition = partition_fluid(options, world.size());
  par::CartesianPlace place;
  par::Communicator cart = world.cartesian(partition.dims, place);
  FluidRanks ranks;
  ranks.box = box_of(partition, place.coords);
  ranks.halo = std::make_unique<FluidHalo>(std::move(cart), place);
  return ranks;
}

namespace {

// A probe field of a sampled state; NaN for a field the fluid does not have.
double probe_field(const fluid::Primitive& q, std::string_view field) {
  if (field == "rho") return q.rho;
  if (field == "u") return q.u;
  if (field == "v") return q.v;
  if (field == "w") return q.w;
  if (field == "p") return q.p;
  return std::numeric_limits<double>::quiet_NaN();
}

constexpr std::size_t share_size = 6; // rho, u, v, w, p weighted, and the weight

std::array<double, share_size> share_values(const fluid::SampleSum& s) {
  const auto& q = s.weighted;
  return {q.rho, q.u, q.v, q.w, q.p, s.weight};
}

fluid::SampleSum share_of(const double* v) {
  return {{v[0], v[1], v[2], v[3], v[4]}, v[5]};
}

} // namespace

double fluid_probe(const fluid::FluidSolver& solver, std::string_view field,
                   const std::array<double, 3>& x, const FluidHalo* ranks) {
  fluid::SampleSum share = solver.sample_sum(x);
  if (ranks) { // the shares of the boxes holding the corners, summed
    auto v = share_values(share);
    ranks->comm().sum(std::span<double>(v));
    share = share_of(v.data());
  }
  return probe_field(fluid::sample_value(share), field);
}

std::vector<double> fluid_probes(const fluid::FluidSolver& solver,
                                 std::span<const ProbeSample> samples, const FluidHalo* ranks) {
  const std::size_t n = samples.size();
  std::vector<double> shares(share_size * n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = share_values(solver.sample_sum(samples[i].x));
    std::copy(v.begin(), v.end(), shares.begin() + std::ptrdiff_t(share_size * i));
  }
  if (ranks) { // every box's shares, summed in rank order (the same on every rank)
    const std::vector<double> all = ranks->comm().all_gather(shares);
    const std::size_t per_rank = shares.size();
    std::copy(all.begin(), all.begin() + std::ptrdiff_t(per_rank), shares.begin());
    for (std::size_t r = 1; r * per_rank < all.size(); ++r)
      for (std::size_t k = 0; k < per_rank; ++k) shares[k] += all[r * per_rank + k];
  }
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i)
    values[i] =
        probe_field(fluid::sample_value(share_of(&shares[share_size * i])), samples[i].field);
  return values;
}

WrittenField write_fluid_fields(const fluid::FluidSolver& solver, const std::filesystem::path& dir,
                                int index, const std::vector<std::string>& only,
                                const FluidHalo* ranks) {
  fluid::CellFields f;
  solver.cell_fields(f);
  std::vector<double> active(f.active.begin(), f.active.end());
  const std::vector<io::VtkField> fields =
      selected_fields({{"p", 1, f.p},
                       {"rho", 1, f.rho},
                       {"velocity", 3, f.velocity, {"x", "y", "z"}},
                       {"active", 1, active}},
                      only);
  if (!ranks) {
    const std::string name = fmt::format("fluid_{:04d}.vtr", index);
    io::write_vtr(dir / name, solver.node_coordinates(0), solver.node_coordinates(1),
                  solver.node_coordinates(2), fields, solver.time());
    return {"fluid", name};
  }
  // design.md 6: a piece per rank, and rank 0's .pvtr (listed in the .pvd) that joins them.
  const fluid::Grid& grid = solver.grid();
  const int rank = ranks->comm().rank(), size = ranks->comm().size();
  const auto piece_name = [&](int r) { return fmt::format("fluid_{:04d}_r{}.vtr", index, r); };
  std::array<int, 3> whole = grid.global_cells_per_axis(), first = grid.offset();
  for (int a = grid.dimensions(); a < 3; ++a) whole[a] = 0;
  io::write_vtr(dir / piece_name(rank), solver.node_coordinates(0), solver.node_coordinates(1),
                solver.node_coordinates(2), fields, solver.time(), {first, whole});
  std::array<double, 6> extent{};
  for (int a = 0; a < 3; ++a) {
    extent[std::size_t(2 * a)] = first[a];
    extent[std::size_t(2 * a + 1)] = first[a] + double(solver.node_coordinates(a).size()) - 1;
  }
  const std::vector<double> extents = ranks->comm().gather(extent);
  const std::string name = fmt::format("fluid_{:04d}.pvtr", index);
  if (rank == 0) {
    std::vector<io::PvtrPieceFile> pieces(static_cast<std::size_t>(size));
    for (int r = 0; r < size; ++r) {
      auto& p = pieces[std::size_t(r)];
      for (std::size_t a = 0; a < 3; ++a) {
        p.first[a] = int(extents[6 * std::size_t(r) + 2 * a]);
        p.last[a] = int(extents[6 * std::size_t(r) + 2 * a + 1]);
      }
      p.file = piece_name(r);
    }
    io::write_pvtr(dir / name, whole, fields, pieces);
  }
  return {"fluid", name};
}

std::vector<std::string> fluid_history_columns() {
  return {"fluid_mass", "fluid_energy",        "max_overpressure",
          "max_speed",  "clipped_cell_stages", "cavitation_energy"};
}

std::vector<double> fluid_history_values(const fluid::FluidSolver& solver, const FluidHalo* ranks) {
  fluid::Totals t = solver.totals();
  const fluid::CavitationTally& c = solver.cavitation();
  std::array<double, 4> sums{t.mass, t.energy, double(c.clipped_cell_stages), c.energy_added};
  if (ranks) {
    ranks->comm().sum(std::span<double>(sums));
    t.max_overpressure = ranks->comm().max(t.max_overpressure);
    t.max_speed = ranks->comm().max(t.max_speed);
  }
  return {sums[0], sums[1], t.max_overpressure, t.max_speed, sums[2], sums[3]};
}

namespace {

// physics.md 6.3: the cut-off's parameters and tally (energy in J, full domain like the totals).
nlohmann::json cavitation_summary(const fluid::FluidSolver& solver, const FluidHalo* ranks) {
  const fluid::CavitationOptions& o = solver.options().cavitation;
  if (o.model == fluid::CavitationModel::none) return {{"model", "none"}};
  const fluid::CavitationTally c = cavitation_tally(solver, ranks);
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

fluid::CavitationTally cavitation_tally(const fluid::FluidSolver& solver, const FluidHalo* ranks) {
  fluid::CavitationTally c = solver.cavitation();
  if (!ranks) return c;
  const par::Communicator& comm = ranks->comm();
  std::array<double, 2> sums{double(c.clipped_cell_stages), c.energy_added};
  comm.sum(std::span<double>(sums));
  const double mine =
      std::isnan(c.first_clip_time) ? std::numeric_limits<double>::infinity() : c.first_clip_time;
  const double first = comm.min(mine);
  // The position of the lowest rank that clipped first, as a sum with zeros elsewhere.
  const double rank = comm.min(mine == first ? double(comm.rank()) : double(comm.size()));
  std::array<double, 3> x{};
  if (rank == comm.rank()) x = c.first_clip_position;
  comm.sum(std::span<double>(x));
  c.clipped_cell_stages = std::uint64_t(sums[0]);
  c.energy_added = sums[1];
  c.first_clip_time = std::isinf(first) ? std::numeric_limits<double>::quiet_NaN() : first;
  c.first_clip_position = x;
  return c;
}

nlohmann::json fluid_summary(const fluid::FluidSolver& solver, const FluidHalo* ranks) {
  nlohmann::json s = {{"cells", solver.cells()},
                      {"active_cells", solver.active_cells()},
                      {"memory_mb", solver.memory_bytes() / 1048576.0},
                      {"min_spacing", solver.grid().min_width()},
                      {"cavitation", cavitation_summary(solver, ranks)}};
  if (!ranks) return s;
  // The whole grid's counts; memory summed over the ranks; the rank's boxes.
  const par::Communicator& comm = ranks->comm();
  std::array<double, 3> sums{double(solver.cells()), double(solver.active_cells()),
                             solver.memory_bytes() / 1048576.0};
  comm.sum(std::span<double>(sums));
  s["cells"] = std::size_t(sums[0]);
  s["active_cells"] = std::size_t(sums[1]);
  s["memory_mb"] = sums[2];
  s["memory_mb_per_rank_max"] = comm.max(solver.memory_bytes() / 1048576.0);
  s["min_spacing"] = comm.min(solver.grid().min_width());
  s["ranks"] = comm.size();
  s["boxes"] = ranks->place().dims;
  s["cells_per_rank"] = {{"min", -comm.max(-double(solver.cells()))},
                         {"max", comm.max(double(solver.cells()))}};
  return s;
}

std::string first_clip_text(const fluid::FluidSolver& solver, std::string_view context,
                            const FluidHalo* ranks) {
  const fluid::CavitationTally c = cavitation_tally(solver, ranks);
  if (c.clipped_cell_stages == 0) return {};
  const auto& x = c.first_clip_position;
  return fmt::format("cavitation cut-off: first clip (p < p_min = {:.4g} MPa) at t = {:.4g} us "
                     "near x = ({:.4g}, {:.4g}, {:.4g}) mm, {}",
                     solver.options().cavitation.p_min * 1e-6, c.first_clip_time * 1e6, x[0] * 1e3,
                     x[1] * 1e3, x[2] * 1e3, context);
}

FluidModel::FluidModel(const io::CaseOptions& options)
    : ranks_(distribute_fluid(options)),
      solver_(options.fluid,
              fluid::incident_wave(options.fluid, options.shock, incident_waveform(options)),
              ranks_.box, ranks_.halo.get()),
      vtk_fields_(options.output.fields) {}

void FluidModel::stop_every_rank() const {
  run::stop_every_rank(ranks_.halo->comm());
}

double FluidModel::stable_dt() const {
  if (!ranks_.halo) return solver_.stable_dt();
  double dt = 0;
  try {
    dt = solver_.stable_dt();
  } catch (...) {
    stop_every_rank();
  }
  return ranks_.halo->comm().min(dt);
}

void FluidModel::advance(double dt) {
  const auto start = std::chrono::steady_clock::now();
  try {
    solver_.advance(dt);
  } catch (...) {
    if (!ranks_.halo) throw;
    stop_every_rank();
  }
  fluid_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  cell_stages_ += static_cast<double>(solver_.active_cells()) * solver_.stages_per_step();
  last_dt_ = dt;
  min_dt_ = min_dt_ > 0 ? std::min(min_dt_, dt) : dt;
  if (!clip_noticed_ && solver_.options().cavitation.model != fluid::CavitationModel::none &&
      cavitation_tally(solver_, ranks_.halo.get()).clipped_cell_stages > 0) {
    clip_noticed_ = true;
    notices_.push_back(
        {true, first_clip_text(solver_, "in the free field (a fluid-only run has no body)",
                               ranks_.halo.get())});
  }
}

void FluidModel::summarize(nlohmann::json& summary) const {
  summary["fluid"] = fluid_summary(solver_, ranks_.halo.get());
  summary["time"]["dt_fluid"] = summary_dt([&] { return stable_dt(); });
  if (ranks_.halo) { // the driver adds these to its performance block
    const FluidHalo& h = *ranks_.halo;
    const double steps = std::max(1.0, double(h.exchanges()) / solver_.stages_per_step());
    summary["performance"] = {{"ranks", h.comm().size()},
                              {"halo_s", h.comm().max(h.seconds())},
                              {"halo_wait_s", h.comm().max(h.wait_seconds())},
                              {"halo_bytes_per_rank_step", h.comm().max(h.bytes_sent()) / steps}};
  }
  summary["time"]["dt_fluid_min"] = min_dt_;
}

} // namespace shockfrac::run
