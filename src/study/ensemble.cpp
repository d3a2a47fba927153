// ensemble_rows: group the runs by their non-seed values, then mean and standard deviation.
#include "study/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace shockfrac::study {

bool is_seed_key(const std::string& key) {
  constexpr std::string_view suffix = "sigma_star.seed";
  return key.size() >= suffix.size() && key.ends_with(suffix);
}

namespace {

std::optional<double> scalar(const nlohmann::json& v) {
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  if (v.is_number()) return v.get<double>();
  return std::nullopt;
}

} // namespace

std::vector<EnsembleRow> ensemble_rows(const StudyOptions& options, const StudyReport& report) {
  std::vector<bool> seed(options.vary.size());
  bool any = false;
  for (std::size_t k = 0; k < seed.size(); ++k) any |= seed[k] = is_seed_key(options.vary[k].key);
  if (!any) return {};
  const auto& columns = summary_columns();
  // Groups in the order their first run appears.
  std::vector<std::vector<std::string>> keys;
  std::map<std::vector<std::string>, std::vector<const RunOutcome*>> groups;
  for (const auto& r : report.runs) {
    std::vector<std::string> key;
    for (std::size_t k = 0; k < r.point.values.size(); ++k)
      key.push_back(seed[k] ? std::string() : r.point.values[k].second);
    if (!groups.contains(key)) keys.push_back(key);
    if (r.status == RunStatus::completed || r.status == RunStatus::skipped)
      groups[key].push_back(&r);
  }
  std::vector<EnsembleRow> rows;
  for (const auto& key : keys) {
    const auto& members = groups[key];
    EnsembleRow mean{"mean", key, {}, static_cast<int>(members.size())};
    EnsembleRow spread{"std", key, {}, mean.members};
    for (const auto& c : columns) {
      double sum = 0.0, sum2 = 0.0;
      int n = 0;
      for (const RunOutcome* r : members)
        if (const auto v = scalar(summary_value(r->summary, c))) sum += *v, sum2 += *v * *v, ++n;
      if (n == 0) {
        mean.column.emplace_back(), spread.column.emplace_back();
        continue;
      }
      const double m = sum / n;
      mean.column.emplace_back(m);
      // Sample standard deviation (n - 1); undefined for one member.
      if (n > 1)
        spread.column.emplace_back(std::sqrt(std::max(0.0, (sum2 - n * m * m) / (n - 1))));
      else
        spread.column.emplace_back();
    }
    rows.push_back(std::move(mean));
    rows.push_back(std::move(spread));
  }
  return rows;
}

} // namespace shockfrac::study
