// Parametric studies (issue 6): the runs of a study, each its own process in its own folder,
// resumable, collected into study.csv with the summary scalars, and plotted.
#pragma once

#include "io/study_options.hpp"
#include "study/study_host.hpp"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace shockfrac::study {

using io::PlotOptions;
using io::StudyOptions;
using io::Variation;

/// One run: its varied values (key, YAML text), the --set overrides and its folder.
struct StudyPoint {
  int index = 0;
  std::vector<std::pair<std::string, std::string>> values;
  std::vector<std::string> overrides; // options.set + values + output.dir
  std::filesystem::path folder;
};

/// The product (or zip) of the varied lists, in order; the first key varies slowest.
std::vector<StudyPoint> study_points(const StudyOptions& options);

/// interrupted: stopped by a signal (its summary says so, or none); not_run: never started
/// because the study was interrupted first. Both run again when the study is resumed.
enum class RunStatus { skipped, completed, failed, interrupted, not_run };

struct RunOutcome {
  StudyPoint point;
  RunStatus status = RunStatus::failed;
  std::string message;
  nlohmann::json summary; // empty when the run produced none
};

struct StudyReport {
  std::vector<RunOutcome> runs;
  std::filesystem::path csv;
  int completed = 0, skipped = 0, failed = 0, interrupted = 0, not_run = 0;
  int signal = 0; // SIGINT or SIGTERM that stopped the study, 0 when it ran to its end
};

/// The summary scalars study.csv lists after the varied keys (JSON key paths).
const std::vector<std::string>& summary_columns();

/// Runs (or skips, when its summary exists and its resolved case is unchanged) every point as the
/// process `host.launch` names, writes study.csv and the plots (`host.plot`); a failing run is
/// reported, the others go on. When `host.interrupted` reports a signal, the running points get
/// it, no other starts, and the partial study.csv is written (no plots). Progress lines go to
/// `log`.
StudyReport run_study(const StudyOptions& options, const StudyHost& host, std::FILE* log);

/// The value at a dotted key path of a summary ("stress.sigma_max.value"), null if absent.
nlohmann::json summary_value(const nlohmann::json& summary, const std::string& path);

} // namespace shockfrac::study
