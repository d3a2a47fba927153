// The runs of a calibration (issue 21): every parameter set is run once, as a point of a zipped
// study in DIR/<stage>/; a later stage that asks for a set an earlier one ran (the scan's, or a
// search step back) gets the earlier sample without a new run.
#pragma once

#include "study/calibration_sample.hpp"
#include "study/study_host.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace shockfrac::study {

struct CalibrationRunSetup {
  std::filesystem::path base;   // case file
  std::vector<std::string> set; // overrides for every run
  std::filesystem::path dir;    // DIR: one folder per stage
  int jobs = 0;
  int shots = 0;            // > 0: each run is a sequence of this many shots, stopping at fracture
  bool vary_length = false; // set solid.damage.regularization.length from each parameter set
};

class CalibrationRuns {
public:
  CalibrationRuns(CalibrationRunSetup setup, const StudyHost& host, std::FILE* log);

  /// The samples of `batch`, in order: the new sets run as the study "calibration <stage>", the
  /// others taken from earlier batches. Throws Interrupted when the study was interrupted.
  std::vector<CalibrationSample> run(const std::vector<CalibrationParameters>& batch,
                                     const std::string& stage);

  /// Every distinct set run so far, in the order first run.
  const std::vector<CalibrationSample>& samples() const { return samples_; }
  /// How many requested sets were already run by an earlier batch.
  int reused() const { return reused_; }

private:
  const CalibrationSample* find(const CalibrationParameters& p) const;

  CalibrationRunSetup setup_;
  const StudyHost& host_;
  std::FILE* log_;
  std::vector<CalibrationSample> samples_;
  int reused_ = 0;
};

} // namespace shockfrac::study
