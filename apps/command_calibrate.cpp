// `shockfrac calibrate CASE [--target 7.6mm] [--s 1.5,4,6] [--alpha 1e-6,1e-5,6] ...`.
#include "cli_study_host.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "study/calibration.hpp"

#include <cstdio>
#include <fmt/format.h>
#include <sstream>

namespace shockfrac::app {
namespace {

// "min,max,count" -> the three values.
void parse_range(const std::string& text, const char* option, double& lo, double& hi, int& n) {
  std::stringstream in(text);
  std::string a, b, c;
  if (!std::getline(in, a, ',') || !std::getline(in, b, ',') || !std::getline(in, c, ','))
    throw InputError(fmt::format("{}: expected min,max,count, got '{}'", option, text));
  lo = core::parse_quantity(a, core::dim::none, option);
  hi = core::parse_quantity(b, core::dim::none, option);
  n = static_cast<int>(core::parse_quantity(c, core::dim::none, option));
}

} // namespace

void add_calibrate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("calibrate",
                                 "Fit Tuler-Butcher s and alpha to a measured fracture location");
  struct Args {
    std::string case_file, target = "7.6 mm", s = "1.5,4,6", alpha = "1e-6,1e-5,6",
                           out = "out/calibration";
    std::vector<std::string> set;
    int iterations = 6, jobs = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("case", args->case_file, "Case file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--target", args->target, "Measured fracture location from the proximal face")
      ->capture_default_str();
  cmd->add_option("--s", args->s, "Scan of s: min,max,count")->capture_default_str();
  cmd->add_option("--alpha", args->alpha, "Scan of alpha_bar (log-spaced): min,max,count")
      ->capture_default_str();
  cmd->add_option("--iterations", args->iterations,
                  "Bisection steps along the ridge, or compass-search steps without a bracket")
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "Concurrent runs (default: the core count)");
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--set", args->set,
                  "Override a case key for every run: key.path=value (repeatable)");
  cmd->callback([args] {
    study::CalibrationOptions o;
    o.base = args->case_file;
    o.set = args->set;
    o.target = core::parse_quantity(args->target, core::dim::length, "--target");
    parse_range(args->s, "--s", o.s_min, o.s_max, o.s_points);
    parse_range(args->alpha, "--alpha", o.alpha_min, o.alpha_max, o.alpha_points);
    o.iterations = args->iterations;
    o.jobs = args->jobs;
    o.dir = args->out;
    const auto r = study::calibrate(o, cli_study_host(), stderr);
    std::printf("calibration of %s against x = %.4g mm (%zu pairs tried)\n",
                args->case_file.c_str(), o.target * 1e3, r.samples.size());
    std::printf("  best: s = %.4g, alpha = %.4g Pa^-1 s^(-1/s): x = %.4g mm, residual %+.3g mm\n",
                r.best.s, r.best.alpha, *r.best.location * 1e3, r.residual * 1e3);
    if (!r.bracketed)
      std::printf("  the scan did not bracket the target: %s\n",
                  r.searched ? "a compass search from the closest scanned pair refined it"
                             : "the closest scanned pair is reported");
    for (const auto& p : r.ridge)
      std::printf("  ridge: s = %.4g, alpha = %.4g: x = %.4g mm\n", p.s, p.alpha,
                  *p.location * 1e3);
    std::printf("  table: %s\n  map: %s\n", r.csv.c_str(),
                r.map_png.empty() ? "(none)" : r.map_png.c_str());
  });
}

} // namespace shockfrac::app
