// PartitionedSolidRun (partitioned_solid_run.hpp).
#include "run/partitioned_solid_run.hpp"

#include "run/distributed_solid.hpp"
#include "run/memory_estimate.hpp"
#include "run/solid_pieces.hpp"
#include "run/solid_run.hpp"
#include "run/stop_every_rank.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::run {

double ghost_radius(const solid::SolidOptions& o) {
  const bool nonlocal = o.damage.model == solid::DamageModel::tuler_butcher &&
                        o.damage.regularization.type == solid::Regularization::nonlocal;
  return nonlocal ? o.damage.regularization.length : 0.0;
}

std::string solid_partition_report(const io::CaseOptions& options, int ranks) {
  const solid::SolidModel whole = make_solid(options, nullptr);
  const auto method = solid::default_partition_method();
  const solid::ElementPartition p =
      solid::make_partition(whole.mesh(), ranks, method, ghost_radius(*options.solid));
  std::vector<std::size_t> owned(std::size_t(ranks), 0);
  for (const auto o : p.owner) ++owned[std::size_t(o)];
  std::size_t least_ghosts = whole.elements(), most_ghosts = 0, most_held = 0;
  for (std::size_t q = 0; q < p.ghosts.size(); ++q) {
    const std::size_t g = p.ghosts[q].size();
    least_ghosts = std::min(least_ghosts, g), most_ghosts = std::max(most_ghosts, g);
    most_held = std::max(most_held, owned[q] + g);
  }
  // The solid's arrays scale with the elements a rank holds; rank 0 builds the whole body and
  // keeps it for the outputs (distributed_solid.hpp).
  const double whole_mb = estimate_memory(options).solid / 1048576.0;
  return fmt::format("solid partition: {} ranks by {}, {} elements: {} to {} owned and {} to {} "
                     "ghosts per rank; solid memory per rank about {:.0f} MB for its piece "
                     "(rank 0 also holds the whole body's {:.0f} MB)\n",
                     ranks, method == solid::PartitionMethod::metis ? "METIS" : "bisection",
                     whole.elements(), *std::min_element(owned.begin(), owned.end()),
                     *std::max_element(owned.begin(), owned.end()), least_ghosts, most_ghosts,
                     whole_mb * double(most_held) / double(whole.elements()), whole_mb);
}

std::unique_ptr<solid::SolidModel> whole_solid_on_root(const io::CaseOptions& options,
                                                       const solid::DamageHistory* carried,
                                                       const par::Communicator& comm) {
  if (!comm.root()) return nullptr;
  try {
    return std::make_unique<solid::SolidModel>(make_solid(options, carried));
  } catch (...) { // the other ranks wait for their pieces
    stop_every_rank(comm);
  }
}

PartitionedSolidRun::PartitionedSolidRun(const io::CaseOptions& options,
                                         const solid::DamageHistory* carried)
    : solid_(std::make_unique<DistributedSolid>(
          whole_solid_on_root(options, carried, par::Communicator::world()), *options.solid,
          ghost_radius(*options.solid), par::Communicator::world())),
      load_(waveform::make_waveform(options.load.waveform)), faces_(options.load.faces),
      vtk_fields_(options.output.fields) {}

PartitionedSolidRun::~PartitionedSolidRun() = default;

std::optional<solid::DamageHistory> PartitionedSolidRun::damage_history() const {
  const solid::SolidModel* whole = solid_->gathered();
  if (!whole) return std::nullopt;
  return whole->damage_history();
}

double PartitionedSolidRun::time() const {
  return solid_->piece().model().time();
}

double PartitionedSolidRun::stable_dt() const {
  return solid_->piece().model().stable_dt();
}

void PartitionedSolidRun::advance(double dt) {
  const auto start = std::chrono::steady_clock::now();
  solid::SolidModel& piece = solid_->piece().model();
  piece.set_uniform_pressure(faces_, load_.pressure(piece.time()));
  try {
    solid_->step(dt);
  } catch (...) { // a rank-local failure (a non-finite energy, a ghost's erosion): every rank
    stop_every_rank(solid_->comm());
  }
  solid_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  element_steps_ += static_cast<double>(solid_->elements() - solid_->eroded());
}

std::vector<std::string> PartitionedSolidRun::history_columns() const {
  return solid_history_columns();
}

std::vector<double> PartitionedSolidRun::history_values() const {
  return solid_history_values(solid_->history_row()); // no gather: the reductions
}

double PartitionedSolidRun::probe(std::string_view field, const std::array<double, 3>& x) const {
  const auto* whole = solid_->gathered();
  return whole ? solid_probe(*whole, field, x) : std::numeric_limits<double>::quiet_NaN();
}

std::vector<WrittenField> PartitionedSolidRun::write_fields(const std::filesystem::path& dir,
                                                            int index) const {
  return {write_solid_pieces(*solid_, dir, index, vtk_fields_)};
}

void PartitionedSolidRun::summarize(nlohmann::json& summary) const {
  const auto* whole = solid_->gathered();
  const nlohmann::json partition = solid_->partition_summary();
  if (!whole) return;
  summarize_solid(*whole, summary);
  summary["solid"]["partition"] = partition;
  summary["performance"]["ranks"] = solid_->comm().size();
  summary["performance"]["solid_exchange_s"] = solid_->exchange_seconds();
}

} // namespace shockfrac::run
