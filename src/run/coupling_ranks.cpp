// CouplingRanks: par's reductions, timed.
#include "run/coupling_ranks.hpp"

#include <chrono>

namespace shockfrac::run {
namespace {
double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

void CouplingRanks::min(std::span<double> values) const {
  const auto start = std::chrono::steady_clock::now();
  comm_.min(values);
  min_seconds_ += since(start);
}

std::vector<double> CouplingRanks::all_gather(std::span<const double> values) const {
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> all = comm_.all_gather(values);
  gather_seconds_ += since(start);
  bytes_ += double(values.size() * sizeof(double));
  return all;
}

} // namespace shockfrac::run
