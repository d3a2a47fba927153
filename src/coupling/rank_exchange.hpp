// What the coupling needs of a distributed run's ranks (design.md 6): element-wise minima and a
// gather onto every rank. run/ implements it over par (only src/par and src/run call MPI).
#pragma once

#include <span>
#include <vector>

namespace shockfrac::coupling {

class RankExchange {
public:
  virtual ~RankExchange() = default;
  /// Element-wise minima over the ranks, in place (every rank gets the same values).
  virtual void min(std::span<double> values) const = 0;
  /// Every rank's values, concatenated in rank order, on every rank.
  virtual std::vector<double> all_gather(std::span<const double> values) const = 0;
};

} // namespace shockfrac::coupling
