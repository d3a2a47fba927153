// CalibrationRuns: a ledger of the sets run so far in front of run_study.
#include "study/calibration_runs.hpp"

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "study/study.hpp"

#include <cmath>
#include <fmt/format.h>

namespace shockfrac::study {
namespace {

// Equal up to the rounding of a step taken and taken back.
bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

} // namespace

CalibrationRuns::CalibrationRuns(CalibrationRunSetup setup, const StudyHost& host, std::FILE* log)
    : setup_(std::move(setup)), host_(host), log_(log) {}

const CalibrationSample* CalibrationRuns::find(const CalibrationParameters& p) const {
  for (const auto& s : samples_)
    if (close(s.s, p.s) && close(s.alpha, p.alpha) && close(s.length, p.length)) return &s;
  return nullptr;
}

std::vector<CalibrationSample> CalibrationRuns::run(const std::vector<CalibrationParameters>& batch,
                                                    const std::string& stage) {
  std::vector<CalibrationParameters> fresh;
  for (const auto& p : batch) {
    const bool repeated = std::any_of(fresh.begin(), fresh.end(), [&](const auto& q) {
      return close(q.s, p.s) && close(q.alpha, p.alpha) && close(q.length, p.length);
    });
    if (find(p) || repeated)
      ++reused_;
    else
      fresh.push_back(p);
  }
  if (batch.size() > fresh.size())
    std::fprintf(log_, "calibrate: %s: %zu of %zu sets already run, not run again\n", stage.c_str(),
                 batch.size() - fresh.size(), batch.size());
  if (!fresh.empty()) {
    StudyOptions study;
    study.name = "calibration " + stage;
    study.base = setup_.base;
    study.set = setup_.set;
    if (setup_.shots > 0)
      study.set.push_back(fmt::format("shots={{count: {}, stop_at_fracture: true}}", setup_.shots));
    study.zip = true;
    study.jobs = setup_.jobs;
    std::string folder = stage;
    for (char& c : folder)
      if (c == ' ') c = '_';
    study.dir = setup_.dir / folder;
    Variation s{"solid.damage.s", {}}, alpha{"solid.damage.alpha", {}},
        length{"solid.damage.regularization.length", {}};
    for (const auto& p : fresh) {
      s.values.push_back(fmt::format("{:.17g}", p.s));
      alpha.values.push_back(fmt::format("{:.17g}", p.alpha));
      length.values.push_back(fmt::format("{:.17g} m", p.length));
    }
    study.vary = {s, alpha};
    if (setup_.vary_length) study.vary.push_back(length);
    const StudyReport report = run_study(study, host_, log_);
    if (report.signal)
      throw Interrupted(fmt::format("{} received during the calibration's stage '{}' (finished "
                                    "runs are kept in {})",
                                    core::signal_name(report.signal), stage, setup_.dir.string()),
                        report.signal);
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      CalibrationSample sample{fresh[i].s, fresh[i].alpha, std::nullopt,
                               stage,      std::nullopt,   fresh[i].length};
      const auto& run = report.runs[i];
      const auto x = summary_value(run.summary, "fracture.location_x");
      const auto shot = summary_value(run.summary, "fracture.first_shot");
      if (run.status == RunStatus::completed || run.status == RunStatus::skipped) {
        if (x.is_number()) sample.location = x.get<double>();
        if (shot.is_number()) sample.first_shot = shot.get<int>();
      }
      samples_.push_back(sample);
    }
  }
  std::vector<CalibrationSample> out;
  for (const auto& p : batch) out.push_back(*find(p));
  return out;
}

} // namespace shockfrac::study
