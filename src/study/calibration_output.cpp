// write_calibration_outputs: one CSV row per set run, then the plotting script.
#include "study/calibration_output.hpp"

#include "io/atomic_file.hpp"
#include "study/two_target.hpp"

#include <cmath>
#include <fmt/format.h>
#include <ostream>

namespace shockfrac::study {
namespace {

std::string optional_number(const std::optional<double>& v) {
  return v ? fmt::format("{:.10g}", *v) : "";
}

void write_one_target(std::ostream& out, const CalibrationOptions& o,
                      const std::vector<CalibrationSample>& samples) {
  out << "stage,s,alpha,location_x,residual\n";
  for (const auto& s : samples)
    out << s.stage << ',' << fmt::format("{:.10g},{:.10g}", s.s, s.alpha) << ','
        << (s.location ? fmt::format("{:.10g},{:.10g}", *s.location, *s.location - o.target) : ",")
        << '\n';
}

// first_shot empty: no fracture within max_shots; objective empty: not admissible.
void write_two_targets(std::ostream& out, const CalibrationOptions& o,
                       const std::vector<CalibrationSample>& samples) {
  out << "stage,s,alpha,length,first_shot,location_x,residual_x,residual_shots,objective\n";
  for (const auto& s : samples) {
    const double j = two_target_objective(s, o);
    out << s.stage << ',' << fmt::format("{:.10g},{:.10g},{:.10g}", s.s, s.alpha, s.length) << ','
        << (s.first_shot ? fmt::format("{}", *s.first_shot) : "") << ','
        << optional_number(s.location) << ','
        << optional_number(s.location ? std::optional(*s.location - o.target) : std::nullopt) << ','
        << (s.first_shot ? fmt::format("{}", *s.first_shot - o.target_shots) : "") << ','
        << (std::isfinite(j) ? fmt::format("{:.10g}", j) : "") << '\n';
  }
}

} // namespace

void write_calibration_outputs(const CalibrationOptions& o, CalibrationResult& result,
                               const StudyHost& host, std::FILE* log) {
  result.csv = o.dir / "calibration.csv";
  io::write_atomically(result.csv, [&](std::ostream& out) {
    if (o.target_shots > 0)
      write_two_targets(out, o, result.samples);
    else
      write_one_target(out, o, result.samples);
  });
  result.map_png = o.dir / "calibration_map.png";
  std::vector<std::string> arguments{result.csv.string(),
                                     "--target",
                                     fmt::format("{}", o.target),
                                     "--best",
                                     fmt::format("{}", result.best.s),
                                     fmt::format("{}", result.best.alpha),
                                     "--out",
                                     result.map_png.string()};
  if (result.length_searched)
    arguments.insert(arguments.end(), {"--best-length", fmt::format("{}", result.best.length)});
  if (o.target_shots > 0)
    arguments.insert(arguments.end(), {"--shots", fmt::format("{}", o.target_shots), "--band",
                                       fmt::format("{}", o.location_tolerance)});
  if (!host.plot("plot_calibration.py", arguments)) {
    std::fprintf(log, "calibrate: the map could not be drawn\n");
    result.map_png.clear();
  }
}

} // namespace shockfrac::study
