// PartitionedSolidRun (partitioned_solid_run.hpp).
#include "run/partitioned_solid_run.hpp"

#include "run/solid_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace shockfrac::run {
namespace {

constexpr int node_tag = 701, element_tag = 702;
constexpr double infinity = std::numeric_limits<double>::infinity();

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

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
  std::size_t least_ghosts = whole.elements(), most_ghosts = 0;
  for (const auto& g : p.ghosts)
    least_ghosts = std::min(least_ghosts, g.size()), most_ghosts = std::max(most_ghosts, g.size());
  return fmt::format("solid partition: {} ranks by {}, {} elements: {} to {} owned and {} to {} "
                     "ghosts per rank\n",
                     ranks, method == solid::PartitionMethod::metis ? "METIS" : "bisection",
                     whole.elements(), *std::min_element(owned.begin(), owned.end()),
                     *std::max_element(owned.begin(), owned.end()), least_ghosts, most_ghosts);
}

PartitionedSolidRun::PartitionedSolidRun(const io::CaseOptions& options)
    : comm_(par::Communicator::world()), method_(solid::default_partition_method()),
      load_(waveform::make_waveform(options.load.waveform)), faces_(options.load.faces),
      vtk_fields_(options.output.fields) {
  // Every rank builds the whole body (the mesh is deterministic) and the same partition.
  whole_ = std::make_unique<solid::SolidModel>(make_solid(options, nullptr));
  const solid::ElementPartition partition =
      solid::make_partition(whole_->mesh(), comm_.size(), method_, ghost_radius(*options.solid));
  piece_ = std::make_unique<solid::PartitionedSolid>(*whole_, partition, comm_.rank());
  partition_digest_ =
      fmt::format("fnv1a64:{:016x}",
                  core::fnv1a_64({reinterpret_cast<const std::uint8_t*>(partition.owner.data()),
                                  partition.owner.size() * sizeof(partition.owner[0])}));
  elements_ = whole_->elements();
  reduce_step();
  reduced_.peak = reduced_.current;
  if (!comm_.root()) whole_.reset();
}

PartitionedSolidRun::~PartitionedSolidRun() = default;

void PartitionedSolidRun::exchange_nodes() {
  const auto& links = piece_->part().links;
  const int nc = piece_->model().components();
  std::vector<std::vector<double>> sent(links.size()), received(links.size());
  {
    par::MessageBatch batch(comm_);
    for (std::size_t i = 0; i < links.size(); ++i) {
      sent[i] = piece_->pack_nodes(links[i].send_nodes);
      received[i].resize(links[i].receive_nodes.size() * 2 * nc);
      batch.send(std::span<const double>(sent[i]), links[i].rank, node_tag);
      batch.receive(std::span<double>(received[i]), links[i].rank, node_tag);
    }
    batch.wait();
  }
  for (std::size_t i = 0; i < links.size(); ++i)
    piece_->unpack_nodes(links[i].receive_nodes, received[i]);
}

void PartitionedSolidRun::exchange_elements() {
  const auto& links = piece_->part().links;
  std::vector<std::vector<double>> sent(links.size()), received(links.size());
  {
    par::MessageBatch batch(comm_);
    for (std::size_t i = 0; i < links.size(); ++i) {
      sent[i] = piece_->pack_elements(links[i].send_elements);
      received[i].resize(links[i].receive_elements.size() * 5);
      batch.send(std::span<const double>(sent[i]), links[i].rank, element_tag);
      batch.receive(std::span<double>(received[i]), links[i].rank, element_tag);
    }
    batch.wait();
  }
  for (std::size_t i = 0; i < links.size(); ++i)
    piece_->unpack_elements(links[i].receive_elements, received[i]);
}

// The whole body's diagnostics of the step: summed shares, the ledger's running maxima
// (close_ledger), sigma_1 with the lowest element holding it, and the first erosion's peak and
// critical zone.
void PartitionedSolidRun::reduce_step() {
  const solid::PartitionShares s = piece_->shares();
  std::array<double, solid::PartitionShares::count> sums = s.sums;
  comm_.sum(std::span<double>(sums));
  auto& r = reduced_;
  r.sums = sums;
  const double work = sums[0], kinetic = sums[2], strain = sums[3], damage = sums[4];
  const double eroded = sums[5], viscous = sums[6], initial = sums[10];
  if (piece_->model().steps() > 0) {
    r.work_max = std::max(r.work_max, work);
    r.residual_max = std::max(
        r.residual_max, std::abs(work + initial - (kinetic + strain + damage + eroded + viscous)));
  }
  const double value = comm_.max(s.sigma1_max);
  const double lowest = -comm_.max(s.sigma1_max == value ? -double(s.sigma1_element) : -infinity);
  r.current = {value, {}, piece_->model().time(), std::uint32_t(lowest)};
  if (whole_) r.current.position = whole_->centroid(r.current.element);
  if (r.current.value > r.peak.value) r.peak = r.current;
  const auto eroded_step = std::size_t(sums[12]);
  if (eroded_ == 0 && eroded_step > 0) {
    r.peak_before_fracture = r.peak;
    const solid::CriticalZone z = piece_->critical_zone_share();
    solid::CriticalZone all;
    all.elements = std::size_t(comm_.sum(double(z.elements)));
    for (int k = 0; k < 3; ++k) {
      all.min[k] = comm_.min(z.elements ? z.min[k] : infinity);
      all.max[k] = comm_.max(z.elements ? z.max[k] : -infinity);
    }
    r.critical_zone = all;
  }
  eroded_ += eroded_step;
}

void PartitionedSolidRun::advance(double dt) {
  const auto start = std::chrono::steady_clock::now();
  piece_->model().set_uniform_pressure(faces_, load_.pressure(piece_->model().time()));
  piece_->advance_nodes(dt);
  const auto halo = std::chrono::steady_clock::now();
  exchange_nodes();
  exchange_seconds_ += seconds_since(halo);
  piece_->advance_elements(dt);
  const auto ghosts = std::chrono::steady_clock::now();
  exchange_elements();
  reduce_step();
  exchange_seconds_ += seconds_since(ghosts);
  solid_seconds_ += seconds_since(start);
  element_steps_ += static_cast<double>(elements_ - eroded_);
}

void PartitionedSolidRun::gather() const {
  if (gathered_steps_ == piece_->model().steps()) return;
  const std::vector<double> pieces = comm_.gather(solid::pack_owned_state(*piece_));
  if (whole_) solid::assign_gathered_state(*whole_, pieces, reduced_, *piece_);
  gathered_steps_ = piece_->model().steps();
}

std::vector<std::string> PartitionedSolidRun::history_columns() const {
  return solid_history_columns();
}

std::vector<double> PartitionedSolidRun::history_values() const {
  gather();
  if (whole_) return solid_history_values(*whole_);
  return std::vector<double>(solid_history_columns().size(), 0.0);
}

double PartitionedSolidRun::probe(std::string_view field, const std::array<double, 3>& x) const {
  gather();
  return whole_ ? solid_probe(*whole_, field, x) : std::numeric_limits<double>::quiet_NaN();
}

std::vector<WrittenField> PartitionedSolidRun::write_fields(const std::filesystem::path& dir,
                                                            int index) const {
  gather();
  if (whole_) return {write_solid_fields(*whole_, dir, index, vtk_fields_)};
  return {{"solid", fmt::format("solid_{:04d}.vtu", index)}};
}

void PartitionedSolidRun::summarize(nlohmann::json& summary) const {
  gather();
  if (!whole_) return;
  summarize_solid(*whole_, summary);
  std::size_t ghosts = 0;
  for (const auto o : piece_->part().owned_element) ghosts += !o;
  summary["solid"]["partition"] = {
      {"ranks", comm_.size()},
      {"method", method_ == solid::PartitionMethod::metis ? "metis" : "bisection"},
      {"rank0_elements", piece_->part().element_global.size() - ghosts},
      {"rank0_ghosts", ghosts}};
  summary["performance"]["ranks"] = comm_.size();
  summary["performance"]["solid_exchange_s"] = exchange_seconds_;
}

} // namespace shockfrac::run
