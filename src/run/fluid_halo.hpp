// The fluid's halo exchange over par (design.md 6): the ghost layers on a box's cut sides from
// the neighbouring ranks' interiors, every Runge-Kutta stage, in non-blocking messages posted by
// start() and completed by finish(); time and bytes tallied.
#pragma once

#include "fluid/halo_exchange.hpp"
#include "par/communicator.hpp"

#include <vector>

namespace shockfrac::run {

class FluidHalo : public fluid::HaloExchange {
public:
  /// `comm`: the Cartesian communicator the neighbours in `place` belong to.
  FluidHalo(par::Communicator comm, const par::CartesianPlace& place);

  fluid::SharedSides shared_sides() const override;
  void start(const fluid::Grid& grid, const fluid::Fields& w) override;
  void finish(const fluid::Grid& grid, fluid::Fields& w) override;

  const par::Communicator& comm() const { return comm_; }
  const par::CartesianPlace& place() const { return place_; }
  /// Seconds in start() and finish() (packing, messages, unpacking), and the part spent waiting
  /// for the messages in finish().
  double seconds() const { return seconds_; }
  double wait_seconds() const { return wait_seconds_; }
  double bytes_sent() const { return bytes_sent_; }
  long exchanges() const { return exchanges_; }

private:
  par::Communicator comm_;
  par::CartesianPlace place_;
  par::MessageBatch batch_;                         // the messages between start() and finish()
  std::vector<std::vector<double>> send_, receive_; // per side
  double seconds_ = 0, wait_seconds_ = 0, bytes_sent_ = 0;
  long exchanges_ = 0;
};

} // namespace shockfrac::run
