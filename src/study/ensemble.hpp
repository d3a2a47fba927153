// Ensembles of statistical specimens (physics.md 6.5): a study that varies the specimen's seed
// gets, for every combination of its other varied keys, the mean and the standard deviation of
// each summary scalar over the seeds' completed runs.
#pragma once

#include "study/study.hpp"

#include <optional>
#include <string>
#include <vector>

namespace shockfrac::study {

/// A varied key that draws a new specimen (solid.damage.sigma_star.seed).
bool is_seed_key(const std::string& key);

struct EnsembleRow {
  std::string statistic;                     // "mean" or "std"
  std::vector<std::string> values;           // per varied key; empty for the seed
  std::vector<std::optional<double>> column; // per summary_columns(); none if not numeric
  int members = 0;                           // completed runs in the group
};

/// Two rows (mean, sample standard deviation) per group of runs that differ only in the seed;
/// none when no varied key is a seed. Booleans count as 0 and 1 (the mean is a fraction).
std::vector<EnsembleRow> ensemble_rows(const StudyOptions& options, const StudyReport& report);

} // namespace shockfrac::study
