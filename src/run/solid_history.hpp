// The solid's columns of history.csv (design.md 5): one row from a model, or from a
// partitioned solid's reductions (distributed_solid.hpp).
#pragma once

#include "solid/solid_model.hpp"

#include <string>
#include <vector>

namespace shockfrac::run {

/// History: kinetic and strain energy, D_avg, max sigma_1 now, eroded count, the energy ledger
/// (physics.md 6.2). A row is taken from one model, or reduced over a partitioned solid's ranks
/// (distributed_solid.hpp).
struct SolidHistoryRow {
  double kinetic = 0.0, strain = 0.0, D_avg = 0.0, sigma1_max = 0.0, eroded = 0.0;
  solid::EnergyBalance balance;
};
std::vector<std::string> solid_history_columns();
SolidHistoryRow solid_history_row(const solid::SolidModel& model);
std::vector<double> solid_history_values(const SolidHistoryRow& row);
inline std::vector<double> solid_history_values(const solid::SolidModel& model) {
  return solid_history_values(solid_history_row(model));
}

} // namespace shockfrac::run
