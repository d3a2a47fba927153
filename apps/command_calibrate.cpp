// `shockfrac calibrate CASE [--target 7.6mm] [--shots 5] [--s 1.5,4,6] [--alpha 1e-6,1e-5,6]
// [--length 0.05mm,0.2mm,3] ...`: one target (location) or two (location and shots-to-fracture).
#include "cli_study_host.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/units.hpp"
#include "study/calibration.hpp"

#include <cstdio>
#include <fmt/format.h>
#include <sstream>

namespace shockfrac::app {
namespace {

// "min,max,count" -> the three values (min and max of dimension `d`, in SI).
void parse_range(const std::string& text, const char* option, core::Dimension d, double& lo,
                 double& hi, int& n) {
  std::stringstream in(text);
  std::string a, b, c;
  if (!std::getline(in, a, ',') || !std::getline(in, b, ',') || !std::getline(in, c, ','))
    throw InputError(fmt::format("{}: expected min,max,count, got '{}'", option, text));
  lo = core::parse_quantity(a, d, option);
  hi = core::parse_quantity(b, d, option);
  const double count = core::parse_quantity(c, core::dim::none, option);
  if (!(count >= 1) || count != static_cast<int>(count))
    throw InputError(fmt::format("{}: expected a whole count >= 1, got '{}'", option, c));
  n = static_cast<int>(count);
}

void print_result(const study::CalibrationOptions& o, const study::CalibrationResult& r,
                  const std::string& case_file) {
  if (o.target_shots > 0)
    std::printf("calibration of %s against x = %.4g mm after %d shots (%zu sets run, %d asked "
                "for again and not rerun)\n",
                case_file.c_str(), o.target * 1e3, o.target_shots, r.samples.size(), r.reused);
  else
    std::printf("calibration of %s against x = %.4g mm (%zu pairs run, %d asked for again and "
                "not rerun)\n",
                case_file.c_str(), o.target * 1e3, r.samples.size(), r.reused);
  std::printf("  best: s = %.4g, alpha = %.4g Pa^-1 s^(-1/s)", r.best.s, r.best.alpha);
  if (r.length_searched) std::printf(", l = %.4g mm", r.best.length * 1e3);
  std::printf(": x = %.4g mm, residual %+.3g mm\n", *r.best.location * 1e3, r.residual * 1e3);
  if (o.target_shots > 0) {
    std::printf("  shots to fracture: %d, residual %+d shots; objective %.4g "
                "(tolerance %.3g mm per shot)\n",
                *r.best.first_shot, *r.shots_residual, r.objective, o.location_tolerance * 1e3);
    if (o.target_shots > 1) std::printf("  a single shot does not fracture at this set\n");
  } else if (!r.bracketed) {
    std::printf("  the scan did not bracket the target: %s\n",
                r.searched ? "a compass search from the closest scanned pair refined it"
                           : "the closest scanned pair is reported");
  }
  for (const auto& p : r.ridge)
    std::printf("  ridge: s = %.4g, alpha = %.4g: x = %.4g mm\n", p.s, p.alpha, *p.location * 1e3);
  std::printf("  table: %s\n  map: %s\n", r.csv.c_str(),
              r.map_png.empty() ? "(none)" : r.map_png.c_str());
}

} // namespace

void add_calibrate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Fit Tuler-Butcher s and alpha (and l) to a measured fracture location and shot count");
  struct Args {
    std::string case_file, target = "7.6 mm", s = "1.5,4,6", alpha = "1e-6,1e-5,6", length,
                           tolerance = "0.34 mm", out = "out/calibration";
    std::vector<std::string> set, argv;
    int iterations = 6, jobs = 0, shots = 0, max_shots = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("case", args->case_file, "Case file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--target", args->target, "Measured fracture location from the proximal face")
      ->capture_default_str();
  cmd->add_option("--shots", args->shots,
                  "Measured shots to first fracture: calibrate against both targets "
                  "(each run a shot sequence)");
  cmd->add_option("--max-shots", args->max_shots,
                  "Shots per run of the two-target calibration (default: 2 x --shots)");
  cmd->add_option("--location-tolerance", args->tolerance,
                  "Location that weighs as much as one shot in the two-target objective")
      ->capture_default_str();
  cmd->add_option("--s", args->s, "Scan of s: min,max,count")->capture_default_str();
  cmd->add_option("--alpha", args->alpha, "Scan of alpha_bar (log-spaced): min,max,count")
      ->capture_default_str();
  cmd->add_option("--length", args->length,
                  "Scan of the nonlocal length l (log-spaced; regularised cases, with --shots): "
                  "min,max,count (default: l/2,2l,3 of the case)");
  cmd->add_option("--iterations", args->iterations,
                  "Bisection steps along the ridge, or compass-search steps")
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "Concurrent runs (default: the core count)");
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--set", args->set,
                  "Override a case key for every run: key.path=value (repeatable)");
  cmd->callback([args, cmd] {
    study::CalibrationOptions o;
    o.base = args->case_file;
    o.set = args->set;
    o.target = core::parse_quantity(args->target, core::dim::length, "--target");
    o.target_shots = args->shots;
    if (cmd->count("--shots") && args->shots < 1)
      throw InputError(
          fmt::format("--shots: expected a number of shots >= 1, got {}", args->shots));
    o.max_shots = args->max_shots;
    if (cmd->count("--max-shots") && args->shots < 1)
      throw InputError("--max-shots: expected --shots N with it (the two-target calibration)");
    o.location_tolerance =
        core::parse_quantity(args->tolerance, core::dim::length, "--location-tolerance");
    parse_range(args->s, "--s", core::dim::none, o.s_min, o.s_max, o.s_points);
    parse_range(args->alpha, "--alpha", core::dim::none, o.alpha_min, o.alpha_max, o.alpha_points);
    if (!args->length.empty())
      parse_range(args->length, "--length", core::dim::length, o.length_min, o.length_max,
                  o.length_points);
    o.iterations = args->iterations;
    o.jobs = args->jobs;
    o.dir = args->out;
    core::catch_interrupts();
    try {
      print_result(o, study::calibrate(o, cli_study_host(), stderr), args->case_file);
    } catch (const Interrupted&) {
      std::string again = fmt::format("shockfrac calibrate {} --target '{}' --s {} --alpha {}",
                                      args->case_file, args->target, args->s, args->alpha);
      if (args->shots > 0) again += fmt::format(" --shots {}", args->shots);
      if (args->max_shots > 0) again += fmt::format(" --max-shots {}", args->max_shots);
      if (!args->length.empty()) again += fmt::format(" --length '{}'", args->length);
      again += fmt::format(" --iterations {} --out {}", args->iterations, args->out);
      for (const auto& s : args->set) again += fmt::format(" --set '{}'", s);
      std::fprintf(stderr, "calibrate: to resume (finished runs are kept): %s\n", again.c_str());
      throw;
    }
  });
}

} // namespace shockfrac::app
