// The coupling's view of a distributed run's ranks (coupling/rank_exchange.hpp) over par, with
// the time and bytes of its messages for the summary's performance block.
#pragma once

#include "coupling/rank_exchange.hpp"
#include "par/communicator.hpp"

namespace shockfrac::run {

class CouplingRanks final : public coupling::RankExchange {
public:
  explicit CouplingRanks(const par::Communicator& comm) : comm_(comm) {}
  void min(std::span<double> values) const override;
  std::vector<double> all_gather(std::span<const double> values) const override;
  /// Seconds in all_gather (the load exchange: every rank's interface stars) and in min (the
  /// box of the inactive cells, the grid step), and the bytes this rank sent in all_gather.
  double exchange_seconds() const { return gather_seconds_; }
  double min_seconds() const { return min_seconds_; }
  double bytes_sent() const { return bytes_; }

private:
  const par::Communicator& comm_;
  mutable double gather_seconds_ = 0, min_seconds_ = 0, bytes_ = 0;
};

} // namespace shockfrac::run
