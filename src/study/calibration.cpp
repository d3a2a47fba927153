// calibrate: scan, bracket, bisect (or compass search); every batch of runs is a zipped study.
#include "study/calibration.hpp"

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "study/study.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <ostream>

namespace shockfrac::study {
namespace {

struct Pair {
  double s, alpha;
};

// Runs every pair (one zipped study in dir/<stage>) and returns the predicted locations.
std::vector<CalibrationSample> evaluate(const CalibrationOptions& o, const std::vector<Pair>& pairs,
                                        const std::string& stage, const StudyHost& host,
                                        std::FILE* log) {
  StudyOptions study;
  study.name = "calibration " + stage;
  study.base = o.base;
  study.set = o.set;
  study.zip = true;
  study.jobs = o.jobs;
  std::string folder = stage;
  for (char& c : folder)
    if (c == ' ') c = '_';
  study.dir = o.dir / folder;
  Variation s{"solid.damage.s", {}}, alpha{"solid.damage.alpha", {}};
  for (const auto& p : pairs) {
    s.values.push_back(fmt::format("{:.17g}", p.s));
    alpha.values.push_back(fmt::format("{:.17g}", p.alpha));
  }
  study.vary = {s, alpha};
  const StudyReport report = run_study(study, host, log);
  std::vector<CalibrationSample> samples;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    CalibrationSample sample{pairs[i].s, pairs[i].alpha, std::nullopt, stage};
    const auto x = summary_value(report.runs[i].summary, "fracture.location_x");
    if (report.runs[i].status != RunStatus::failed && x.is_number())
      sample.location = x.get<double>();
    samples.push_back(sample);
  }
  return samples;
}

double log_mid(double a, double b) {
  return std::sqrt(a * b);
}

double miss(const CalibrationSample& c, double target) {
  return c.location ? std::abs(*c.location - target) : std::numeric_limits<double>::infinity();
}

} // namespace

std::vector<CalibrationSample> compass_search(const CalibrationOptions& o,
                                              const CalibrationSample& start,
                                              const BatchEvaluator& evaluate) {
  std::vector<CalibrationSample> tried;
  CalibrationSample best = start;
  double ds = o.s_points > 1 ? 0.5 * (o.s_max - o.s_min) / (o.s_points - 1) : 0.0;
  double dlog = 0.5 * std::log(o.alpha_max / o.alpha_min) / (o.alpha_points - 1);
  for (int it = 1; it <= o.iterations && miss(best, o.target) > 1e-6; ++it) {
    std::vector<std::pair<double, double>> pairs;
    auto add = [&](double s, double alpha) {
      s = std::clamp(s, o.s_min, o.s_max);
      alpha = std::clamp(alpha, o.alpha_min, o.alpha_max);
      if (s == best.s && alpha == best.alpha) return;
      for (const auto& p : pairs)
        if (p.first == s && p.second == alpha) return;
      pairs.emplace_back(s, alpha);
    };
    if (ds > 0) {
      add(best.s - ds, best.alpha);
      add(best.s + ds, best.alpha);
    }
    add(best.s, best.alpha * std::exp(-dlog));
    add(best.s, best.alpha * std::exp(dlog));
    if (pairs.empty()) break;
    const auto batch = evaluate(pairs, fmt::format("search {}", it));
    tried.insert(tried.end(), batch.begin(), batch.end());
    const CalibrationSample* step = nullptr;
    for (const auto& c : batch)
      if (miss(c, o.target) < miss(step ? *step : best, o.target)) step = &c;
    if (step) {
      best = *step;
    } else {
      ds *= 0.5;
      dlog *= 0.5;
    }
  }
  return tried;
}

CalibrationResult calibrate(const CalibrationOptions& o, const StudyHost& host, std::FILE* log) {
  if (o.s_points < 1 || o.alpha_points < 2)
    throw InputError("calibrate: need at least 1 s value and 2 alpha values");
  if (!(o.s_min > 0 && o.s_max >= o.s_min))
    throw InputError("calibrate: expected 0 < s_min <= s_max");
  if (!(o.alpha_min > 0 && o.alpha_max > o.alpha_min))
    throw InputError("calibrate: expected 0 < alpha_min < alpha_max");
  CalibrationResult result;
  std::vector<Pair> scan;
  for (int i = 0; i < o.s_points; ++i) {
    const double s =
        o.s_points == 1 ? o.s_min : o.s_min + (o.s_max - o.s_min) * i / (o.s_points - 1);
    for (int j = 0; j < o.alpha_points; ++j)
      scan.push_back(
          {s, o.alpha_min * std::pow(o.alpha_max / o.alpha_min, double(j) / (o.alpha_points - 1))});
  }
  auto scanned = evaluate(o, scan, "scan", host, log);
  result.samples = scanned;

  // Brackets: consecutive alpha values at one s with fractured runs on both sides of the target.
  struct Bracket {
    double s, lo, hi; // alpha
    double f_lo;      // location(lo) - target
  };
  std::vector<Bracket> brackets;
  for (int i = 0; i < o.s_points; ++i) {
    for (int j = 0; j + 1 < o.alpha_points; ++j) {
      const auto& a = scanned[i * o.alpha_points + j];
      const auto& b = scanned[i * o.alpha_points + j + 1];
      if (!a.location || !b.location) continue;
      const double fa = *a.location - o.target, fb = *b.location - o.target;
      if (fa * fb <= 0) {
        brackets.push_back({a.s, a.alpha, b.alpha, fa});
        break; // the first crossing from low alpha: one ridge point per s
      }
    }
  }
  result.bracketed = !brackets.empty();
  std::vector<CalibrationSample> latest(brackets.size());
  for (int it = 1; it <= o.iterations && !brackets.empty(); ++it) {
    std::vector<Pair> mids;
    for (const auto& b : brackets) mids.push_back({b.s, log_mid(b.lo, b.hi)});
    auto refined = evaluate(o, mids, fmt::format("refine {}", it), host, log);
    for (std::size_t k = 0; k < brackets.size(); ++k) {
      result.samples.push_back(refined[k]);
      auto& b = brackets[k];
      if (!refined[k].location) { // no fracture at the midpoint: damage too slow, move up
        b.lo = mids[k].alpha;
        continue;
      }
      latest[k] = refined[k];
      const double f = *refined[k].location - o.target;
      if (f * b.f_lo <= 0)
        b.hi = mids[k].alpha;
      else {
        b.lo = mids[k].alpha;
        b.f_lo = f;
      }
    }
  }
  for (const auto& r : latest)
    if (r.location) result.ridge.push_back(r);

  auto closest = [&] {
    const CalibrationSample* c = &result.samples.front();
    for (const auto& x : result.samples)
      if (miss(x, o.target) < miss(*c, o.target)) c = &x;
    return *c;
  };
  if (!result.bracketed && closest().location) {
    const auto batch = [&](const std::vector<std::pair<double, double>>& pairs,
                           const std::string& stage) {
      std::vector<Pair> ps;
      for (const auto& [s, alpha] : pairs) ps.push_back({s, alpha});
      return evaluate(o, ps, stage, host, log);
    };
    const auto searched = compass_search(o, closest(), batch);
    result.samples.insert(result.samples.end(), searched.begin(), searched.end());
    result.searched = !searched.empty();
  }

  double best = std::numeric_limits<double>::max();
  for (const auto& s : result.samples)
    if (s.location && std::abs(*s.location - o.target) < best) {
      best = std::abs(*s.location - o.target);
      result.best = s;
      result.residual = *s.location - o.target;
    }
  if (!result.best.location)
    throw Error(fmt::format(
        "calibrate: no run of the scan fractured; widen the ranges (runs in {})", o.dir.string()));

  result.csv = o.dir / "calibration.csv";
  io::write_atomically(result.csv, [&](std::ostream& out) {
    out << "stage,s,alpha,location_x,residual\n";
    for (const auto& s : result.samples)
      out << s.stage << ',' << fmt::format("{:.10g},{:.10g}", s.s, s.alpha) << ','
          << (s.location ? fmt::format("{:.10g},{:.10g}", *s.location, *s.location - o.target)
                         : ",")
          << '\n';
  });
  result.map_png = o.dir / "calibration_map.png";
  const std::vector<std::string> arguments{result.csv.string(),
                                           "--target",
                                           fmt::format("{}", o.target),
                                           "--best",
                                           fmt::format("{}", result.best.s),
                                           fmt::format("{}", result.best.alpha),
                                           "--out",
                                           result.map_png.string()};
  if (!host.plot("plot_calibration.py", arguments)) {
    std::fprintf(log, "calibrate: the map could not be drawn\n");
    result.map_png.clear();
  }
  return result;
}

} // namespace shockfrac::study
