// DistributedSolid (distributed_solid.hpp).
#include "run/distributed_solid.hpp"

#include "solid/piece_bytes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>
#include <utility>

namespace shockfrac::run {
namespace {

constexpr int node_tag = 701, element_tag = 702, piece_size_tag = 703, piece_tag = 704;
constexpr double infinity = std::numeric_limits<double>::infinity();

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

DistributedSolid::DistributedSolid(std::unique_ptr<solid::SolidModel> whole,
                                   const solid::SolidOptions& options, double ghost_radius,
                                   const par::Communicator& comm)
    : comm_(comm), whole_(std::move(whole)), method_(solid::default_partition_method()) {
  if (comm_.root() != bool(whole_))
    throw std::logic_error("DistributedSolid: the whole body belongs to rank 0 alone");
  // Rank 0 partitions the body and sends each rank its piece's inputs, one rank at a time (its
  // memory holds one piece's message beyond the body).
  std::vector<std::uint8_t> shared;
  if (whole_) {
    solid::ElementPartition partition =
        solid::make_partition(whole_->mesh(), comm_.size(), method_, ghost_radius);
    const solid::PartIndex index = solid::index_parts(whole_->mesh(), partition);
    for (int r = 1; r < comm_.size(); ++r) {
      const std::vector<std::uint8_t> bytes =
          solid::to_bytes(solid::piece_inputs(*whole_, partition, r, index));
      const std::int64_t size = std::int64_t(bytes.size());
      par::MessageBatch batch(comm_);
      batch.send(std::span<const std::int64_t>(&size, 1), r, piece_size_tag);
      batch.send(std::span<const std::uint8_t>(bytes), r, piece_tag);
      batch.wait();
    }
    piece_ = std::make_unique<solid::PartitionedSolid>(
        solid::piece_inputs(*whole_, partition, 0, index), whole_->options());
    core::StateArchive a; // what every rank keeps of the whole body
    a.put("node_owner", partition.node_owner);
    a.put_value<std::uint64_t>("elements", whole_->elements());
    a.put_value<std::uint64_t>("inherited", whole_->eroded_count());
    a.put_text(
        "digest",
        fmt::format("fnv1a64:{:016x}",
                    core::fnv1a_64({reinterpret_cast<const std::uint8_t*>(partition.owner.data()),
                                    partition.owner.size() * sizeof(partition.owner[0])})));
    shared = a.to_bytes();
  } else {
    receive_piece(options);
  }
  comm_.broadcast(shared);
  const core::StateArchive a = core::StateArchive::from_bytes(shared);
  a.get("node_owner", node_owner_);
  elements_ = std::size_t(a.value<std::uint64_t>("elements"));
  inherited_ = eroded_ = std::size_t(a.value<std::uint64_t>("inherited"));
  partition_digest_ = a.text("digest");
  reduce_step();
  reduced_.peak = reduced_.current;
}

void DistributedSolid::receive_piece(const solid::SolidOptions& options) {
  std::int64_t size = 0;
  {
    par::MessageBatch batch(comm_);
    batch.receive(std::span<std::int64_t>(&size, 1), 0, piece_size_tag);
    batch.wait();
  }
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  {
    par::MessageBatch batch(comm_);
    batch.receive(std::span<std::uint8_t>(bytes), 0, piece_tag);
    batch.wait();
  }
  piece_ =
      std::make_unique<solid::PartitionedSolid>(solid::piece_inputs_from_bytes(bytes), options);
}

DistributedSolid::~DistributedSolid() = default;

void DistributedSolid::exchange_nodes() {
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

void DistributedSolid::exchange_elements() {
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
void DistributedSolid::reduce_step() {
  const solid::PartitionShares s = piece_->shares();
  std::array<double, solid::PartitionShares::count> sums = s.sums;
  comm_.sum(std::span<double>(sums));
  auto& r = reduced_;
  r.sums = sums;
  using S = solid::PartitionShares;
  const double work = sums[S::work], kinetic = sums[S::kinetic], strain = sums[S::strain];
  const double damage = sums[S::damage], eroded = sums[S::eroded], viscous = sums[S::viscous];
  const double initial = sums[S::initial];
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
  const auto eroded_step = std::size_t(sums[S::eroded_step]);
  if (eroded_ == inherited_ && eroded_step > 0) { // this shot's first erosion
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
  eroded_last_.clear();
  const auto events = piece_->model().erosion_events();
  const std::size_t first_new = std::exchange(events_seen_, events.size());
  if (eroded_step == 0) return; // the same sum on every rank: all skip the gather, or none
  // The owned elements this step eroded, on every rank (the wetted surface of coupled runs).
  const auto& part = piece_->part();
  std::vector<double> own;
  for (std::size_t i = first_new; i < events.size(); ++i)
    if (part.owned_element[events[i].element])
      own.push_back(double(part.element_global[events[i].element]));
  for (const double e : comm_.all_gather(own)) eroded_last_.push_back(std::uint32_t(e));
  std::sort(eroded_last_.begin(), eroded_last_.end());
}

solid::StepReport DistributedSolid::step(double dt) {
  piece_->advance_nodes(dt);
  const auto halo = std::chrono::steady_clock::now();
  exchange_nodes();
  exchange_seconds_ += seconds_since(halo);
  solid::StepReport report = piece_->advance_elements(dt);
  const auto ghosts = std::chrono::steady_clock::now();
  exchange_elements();
  const std::size_t before = eroded_;
  reduce_step();
  exchange_seconds_ += seconds_since(ghosts);
  report.eroded = eroded_ - before;
  report.topology_changed = report.eroded > 0;
  return report;
}

SolidHistoryRow DistributedSolid::history_row() const {
  std::array<double, 3> shares = piece_->history_shares();
  comm_.sum(std::span<double>(shares));
  const solid::SolidModel& piece = piece_->model();
  const double f = piece.body_factor();
  using S = solid::PartitionShares;
  const auto& s = reduced_.sums;
  SolidHistoryRow row{
      f * shares[0],          f * s[S::strain_now], shares[2] > 0.0 ? shares[1] / shares[2] : 0.0,
      reduced_.current.value, double(eroded_),      piece.energy_balance()};
  solid::EnergyBalance& e = row.balance; // SolidModel::energy_balance of the whole body
  if (piece.steps() == 0)
    e = {e.time, 0.0, row.kinetic, row.strain, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  else
    e = {e.time,
         f * s[S::work],
         f * s[S::kinetic],
         f * s[S::strain],
         f * s[S::damage],
         f * s[S::eroded],
         f * s[S::viscous],
         f * s[S::initial],
         f * reduced_.work_max,
         f * reduced_.residual_max};
  return row;
}

const solid::SolidModel* DistributedSolid::gathered() const {
  if (gathered_steps_ != piece_->model().steps()) {
    const std::vector<double> pieces = comm_.gather(solid::pack_owned_state(*piece_));
    if (whole_) solid::assign_gathered_state(*whole_, pieces, reduced_, *piece_);
    gathered_steps_ = piece_->model().steps();
  }
  return whole_.get();
}

nlohmann::json DistributedSolid::partition_summary() const {
  const solid::LocalPart& part = piece_->part();
  std::size_t ghosts = 0;
  for (const auto o : part.owned_element) ghosts += !o;
  const double held[] = {double(part.element_global.size()), double(part.node_global.size())};
  const std::vector<double> all = comm_.all_gather(held);
  std::vector<std::size_t> elements, nodes;
  for (std::size_t r = 0; r + 1 < all.size(); r += 2)
    elements.push_back(std::size_t(all[r])), nodes.push_back(std::size_t(all[r + 1]));
  return {{"ranks", comm_.size()},
          {"method", method_ == solid::PartitionMethod::metis ? "metis" : "bisection"},
          {"rank0_elements", part.element_global.size() - ghosts},
          {"rank0_ghosts", ghosts},
          {"elements_held_per_rank", elements},
          {"nodes_held_per_rank", nodes}};
}

} // namespace shockfrac::run
