// CoupledSolidRanks (coupled_solid_ranks.hpp).
#include "run/coupled_solid_ranks.hpp"

#include "core/error.hpp"
#include "run/partitioned_solid_run.hpp"
#include "run/solid_run.hpp"
#include "solid/piece_bytes.hpp"

#include <algorithm>
#include <chrono>

namespace shockfrac::run {

CoupledSolidRanks::CoupledSolidRanks(DistributedSolid& solid, solid::Mesh whole_mesh,
                                     std::vector<std::uint8_t> removed)
    : solid_(solid), mesh_(std::move(whole_mesh)), eroded_(std::move(removed)) {
  if (eroded_.empty()) eroded_.assign(mesh_.elements(), 0);
  if (eroded_.size() != mesh_.elements())
    throw std::logic_error("CoupledSolidRanks: the removed flags do not match the mesh");
  rebuild_surface();
}

void CoupledSolidRanks::rebuild_surface() {
  // physics.md 1.4: the surface one rank would build (solid/surface.hpp), in its order.
  const std::vector<solid::SurfaceFace> faces = solid::wetted_surface(mesh_, eroded_);
  solid_.piece().assign_wetted_surface(faces);
  surface_ = coupling::surface_of(faces, mesh_.geometry);
  // Each surface node comes from its owner; the gather concatenates the ranks in rank order.
  const par::Communicator& comm = solid_.comm();
  std::vector<std::vector<std::uint32_t>> by_rank(std::size_t(comm.size()));
  for (std::size_t k = 0; k < surface_.node_of.size(); ++k)
    by_rank[std::size_t(solid_.node_owner()[surface_.node_of[k]])].push_back(std::uint32_t(k));
  received_.clear();
  for (const auto& nodes : by_rank) received_.insert(received_.end(), nodes.begin(), nodes.end());
  const auto& held = solid_.piece().part().node_global;
  own_nodes_.clear();
  for (const auto k : by_rank[std::size_t(comm.rank())])
    own_nodes_.push_back(std::uint32_t(
        std::lower_bound(held.begin(), held.end(), surface_.node_of[k]) - held.begin()));
}

void CoupledSolidRanks::save_state(core::StateArchive& a, const std::string& name) const {
  a.put(name, eroded_);
}

void CoupledSolidRanks::restore_state(const core::StateArchive& a, const std::string& name) {
  std::vector<std::uint8_t> eroded;
  a.get(name, eroded);
  if (eroded.size() != eroded_.size())
    throw InputError("checkpoint: the whole body's eroded flags do not match its mesh");
  eroded_ = std::move(eroded);
  rebuild_surface();
}

solid::StepReport CoupledSolidRanks::step(double dt) {
  const solid::StepReport report = solid_.step(dt);
  if (report.topology_changed) {
    for (const auto e : solid_.eroded_by_last_step()) eroded_[e] = 1;
    rebuild_surface();
  }
  return report;
}

const coupling::Surface& CoupledSolidRanks::surface_at(std::span<const double> u,
                                                       std::span<const double> v) {
  const auto start = std::chrono::steady_clock::now();
  const int nc = solid_.piece().model().components();
  std::vector<double> own;
  own.reserve(own_nodes_.size() * 2 * std::size_t(nc));
  for (const auto n : own_nodes_) {
    for (int c = 0; c < nc; ++c) own.push_back(u[std::size_t(n) * nc + c]);
    for (int c = 0; c < nc; ++c) own.push_back(v[std::size_t(n) * nc + c]);
  }
  const std::vector<double> all = solid_.comm().all_gather(own);
  bytes_ += double(own.size() * sizeof(double));
  // The arithmetic of move_surface (solver_adapters.hpp): the reference position plus u.
  coupling::Surface& s = surface_.surface;
  const double* value = all.data();
  for (const auto k : received_) {
    Vec3 x = mesh_.nodes[surface_.node_of[k]], w{};
    for (int c = 0; c < nc; ++c) x[c] += *value++;
    for (int c = 0; c < nc; ++c) w[c] = *value++;
    s.x[k] = x;
    s.v[k] = w;
  }
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

solid::SolidModel& CoupledSolid::stepped() {
  return whole ? *whole : distributed->piece().model();
}

const solid::SolidModel& CoupledSolid::stepped() const {
  return whole ? *whole : distributed->piece().model();
}

const solid::SolidModel* CoupledSolid::current() const {
  return whole ? whole.get() : distributed->gathered();
}

SolidHistoryRow CoupledSolid::history_row() const {
  return whole ? solid_history_row(*whole) : distributed->history_row();
}

const solid::Mesh& CoupledSolid::whole_mesh() const {
  return whole ? whole->mesh() : ranks->whole_mesh();
}

CoupledSolid make_coupled_solid(const io::CaseOptions& options, const solid::DamageHistory* carried,
                                bool partitioned) {
  CoupledSolid s;
  if (!partitioned) {
    s.whole = std::make_unique<solid::SolidModel>(make_solid(options, carried));
    return s;
  }
  // Rank 0 builds the body; every rank keeps its mesh and which elements a previous shot
  // removed (the wetted surface, CoupledSolidRanks).
  const par::Communicator& comm = par::Communicator::world();
  std::unique_ptr<solid::SolidModel> whole = whole_solid_on_root(options, carried, comm);
  std::vector<std::uint8_t> bytes =
      whole ? solid::to_bytes(whole->mesh()) : std::vector<std::uint8_t>{};
  comm.broadcast(bytes);
  solid::Mesh mesh = whole ? whole->mesh() : solid::mesh_from_bytes(bytes);
  bytes = {};
  std::vector<std::uint8_t> removed = carried ? carried->removed : std::vector<std::uint8_t>{};
  comm.broadcast(removed);
  s.distributed = std::make_unique<DistributedSolid>(std::move(whole), *options.solid,
                                                     ghost_radius(*options.solid), comm);
  s.ranks =
      std::make_unique<CoupledSolidRanks>(*s.distributed, std::move(mesh), std::move(removed));
  return s;
}

} // namespace shockfrac::run
