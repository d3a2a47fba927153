// `shockfrac waveform`: features, energy (Eq. 20-25), tables, samples, plots and fits of incident
// shock waveforms (physics.md 2.3-2.5). All numbers in JSON and CSV output are SI.
#include "commands.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "plot_script.hpp"
#include "waveform/acoustic_energy.hpp"
#include "waveform/features.hpp"
#include "waveform/fit.hpp"
#include "waveform/onset.hpp"
#include "waveform/presets.hpp"
#include "waveform/radial_profile.hpp"
#include "waveform/waveform.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <unistd.h>
#include <vector>

namespace shockfrac::app {
namespace {

namespace sw = waveform;
namespace fs = std::filesystem;
using nlohmann::json;

// Command-line values as typed; quantities keep their text until parsed with their key.
struct Args {
  std::string preset, trace, interpolation = "spline";
  double alpha = 1.45, beta = 4.6, t1 = 0.00217, scale = 1.0;
  std::string duration = "10us", p_max = "52MPa", diameter = "9.43mm", radial = "none";
  std::string time_unit, pressure_unit, onset;
  bool truncate = false, json = false, table = false;
  std::string csv, plot;
  int samples = 10001;
};

struct FitArgs {
  std::string trace, duration, p_max, diameter = "9.43mm", radial = "none";
  std::string tensile_peak, rise_time, energy, zero_crossing;
  std::string time_unit, pressure_unit, onset;
  double t1 = 0.00217;
  bool json = false;
  std::string plot;
};

double quantity(const std::string& text, core::Dimension d, const char* key) {
  return core::parse_quantity(text, d, key);
}

// --onset: auto or a time of the trace (waveform/onset.hpp); empty: the first sample.
void set_onset(sw::WaveformSpec& spec, const std::string& onset) {
  if (onset.empty()) return;
  if (onset == "auto") {
    spec.onset_auto = true;
    return;
  }
  try {
    spec.onset_time = quantity(onset, core::dim::time, "--onset");
  } catch (const InputError&) {
    throw InputError(
        fmt::format("--onset: expected auto or a time of the trace (e.g. 1.2us), got '{}'", onset));
  }
}

// The fitted waveform as a case's waveform block (docs/case-reference.md), to paste.
std::string yaml_block(const sw::FitResult& fit, const std::string& source) {
  return fmt::format("# Eq. 22 fitted to {}: paste under shock: (or solid.load:) in a case\n"
                     "waveform:\n  model: eq22\n  alpha: {:.6g}\n  beta: {:.6g}\n  t1: {:.6g}\n"
                     "  duration: {:.6g} us\n  p_max: {:.6g} MPa\n",
                     source, fit.params.alpha, fit.params.beta, fit.params.t1, fit.duration * 1e6,
                     fit.p_max * 1e-6);
}

sw::RadialProfile radial_profile(const std::string& name) {
  if (auto p = sw::parse_radial_profile(name)) return *p;
  throw InputError(
      fmt::format("--radial-profile: expected none or lithotripter_focal, got '{}'", name));
}

sw::Interpolation interpolation(const std::string& name) {
  if (name == "spline") return sw::Interpolation::spline;
  if (name == "linear") return sw::Interpolation::linear;
  throw InputError(fmt::format("--interpolation: expected spline or linear, got '{}'", name));
}

// Everything the command reports about one waveform.
struct Report {
  std::string name;
  sw::Waveform w;
  sw::WaveformFeatures f;
  sw::AcousticEnergy e;
  double diameter;
  sw::RadialProfile profile;
};

Report describe(std::string name, const sw::Waveform& w, double diameter,
                sw::RadialProfile profile) {
  return {std::move(name), w,      sw::features(w), sw::acoustic_energy(w, diameter, profile),
          diameter,        profile};
}

double peak_pressure(const Report& r) {
  return r.w.params() ? r.w.nominal_p_max() * r.w.scale() : r.f.p_peak;
}

json optional_json(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

json to_json(const Report& r) {
  const auto& q = r.w.params();
  json j;
  j["name"] = r.name;
  j["source"] = q ? "eq22" : "trace";
  j["alpha"] = q ? json(q->alpha) : json(nullptr);
  j["beta"] = q ? json(q->beta) : json(nullptr);
  j["t1"] = q ? json(q->t1) : json(nullptr);
  j["K"] = q ? json(r.w.K()) : json(nullptr);
  j["duration"] = r.w.duration();
  j["p_max"] = peak_pressure(r);
  j["scale"] = r.w.scale();
  j["truncate_tensile"] = r.w.is_truncated();
  j["p_min"] = r.f.p_min;
  j["t_min"] = r.f.t_min;
  j["t_r"] = r.f.t_r;
  j["t_r_approx"] = optional_json(r.f.t_r_approx);
  j["zero_crossing"] = optional_json(r.f.zero_crossing);
  j["E_p"] = r.e.E_p;
  j["E_p_tensile"] = r.e.E_p_tensile;
  j["area"] = r.e.area;
  j["weighted_area"] = r.e.weighted_area;
  j["diameter"] = r.diameter;
  j["radial_profile"] = std::string(sw::to_string(r.profile));
  return j;
}

std::string us(double t) {
  return fmt::format("{:.4g} us", t * 1e6);
}
std::string mpa(double p) {
  return fmt::format("{:.4g} MPa", p / 1e6);
}

void print_report(const Report& r) {
  const auto line = [](const char* key, const std::string& value) {
    std::printf("  %-15s %s\n", key, value.c_str());
  };
  const auto& q = r.w.params();
  std::printf("waveform %s (%s)\n", r.name.c_str(), q ? "Eq. 22" : "measured trace");
  if (q) {
    line("alpha", fmt::format("{:g}", q->alpha));
    line("beta", fmt::format("{:g}", q->beta));
    line("t1_bar", fmt::format("{:g}", q->t1));
    line("K", fmt::format("{:.4f}", r.w.K()));
  }
  line("duration T", us(r.w.duration()));
  line("p_max", mpa(peak_pressure(r)) +
                    (r.w.scale() != 1.0 ? fmt::format(" (scale {:g})", r.w.scale()) : ""));
  line("tensile peak", r.f.p_min < 0 ? mpa(r.f.p_min) + " at " + us(r.f.t_min) : "none");
  line("rise time t_r",
       fmt::format("{:.2f} ns (Eq. 25)", r.f.t_r * 1e9) +
           (r.f.t_r_approx ? fmt::format(", Eq. 24: {:.2f} ns", *r.f.t_r_approx * 1e9) : ""));
  line("zero crossing", r.f.zero_crossing ? us(*r.f.zero_crossing) : "none");
  if (r.w.is_truncated())
    line("tensile phase", "truncated (p clipped at 0 after the zero crossing)");
  line("E_p",
       fmt::format("{:.4g} mJ (Eq. 20, d = {:g} mm, area {:.4g} mm^2, radial profile {})",
                   r.e.E_p * 1e3, r.diameter * 1e3, r.e.area * 1e6, sw::to_string(r.profile)));
  line("E_p tensile", fmt::format("{:.4g} mJ", r.e.E_p_tensile * 1e3));
}

void print_table(const std::vector<Report>& rows) {
  std::printf("%-16s %6s %5s %8s %6s %7s %7s %6s %7s %7s %7s\n", "shock", "alpha", "beta", "t1_bar",
              "K", "p_max", "p_min", "t_r", "t_r~24", "E_p", "E_p-");
  std::printf("%-16s %6s %5s %8s %6s %7s %7s %6s %7s %7s %7s\n", "", "", "", "", "", "MPa", "MPa",
              "ns", "ns", "mJ", "mJ");
  for (const auto& r : rows) {
    const auto& q = *r.w.params();
    std::printf("%-16s %6.2f %5.2f %8.5f %6.3f %7.2f %7.3f %6.1f %7.1f %7.3f %7.3f\n",
                r.name.c_str(), q.alpha, q.beta, q.t1, r.w.K(), peak_pressure(r) / 1e6,
                r.f.p_min / 1e6, r.f.t_r * 1e9, *r.f.t_r_approx * 1e9, r.e.E_p * 1e3,
                r.e.E_p_tensile * 1e3);
  }
  if (!rows.empty())
    std::printf("(E_p by Eq. 20 over a disc of d = %g mm, radial profile %s)\n",
                rows[0].diameter * 1e3, std::string(sw::to_string(rows[0].profile)).c_str());
}

// Writes columns t_s, <name>_Pa... sampled at n uniform times over the longest duration.
void write_samples(const std::string& path, const std::vector<const Report*>& rows, int n) {
  if (n < 2) throw InputError(fmt::format("--samples: expected at least 2, got {}", n));
  double T = 0.0;
  for (const auto* r : rows) T = std::max(T, r->w.duration());
  if (const auto dir = fs::path(path).parent_path(); !dir.empty()) fs::create_directories(dir);
  std::ofstream out(path);
  if (!out) throw InputError(fmt::format("--csv: cannot write '{}'", path));
  out << "t_s";
  for (const auto* r : rows) out << ',' << r->name << "_Pa";
  out << '\n';
  for (int i = 0; i < n; ++i) {
    const double t = T * i / (n - 1);
    out << fmt::format("{:.9e}", t);
    for (const auto* r : rows) out << fmt::format(",{:.9e}", r->w.pressure(t));
    out << '\n';
  }
  if (!out) throw InputError(fmt::format("--csv: error writing '{}'", path));
}

// Calls scripts/plot_waveform.py (Debian's python3, which has numpy and matplotlib).
void plot(const std::string& csv, const std::string& png, const std::string& title) {
  if (const auto dir = fs::path(png).parent_path(); !dir.empty()) fs::create_directories(dir);
  const std::vector<std::string> arguments{csv, png, "--title", title};
  if (!run_plot_script("plot_waveform.py", arguments)) {
    std::string command;
    for (const auto& a : plot_script_argv("plot_waveform.py", arguments))
      command += (command.empty() ? "" : " ") + a;
    throw Error(fmt::format("plotting '{}' failed ({})", png, command));
  }
}

// Writes the samples to --csv (or a temporary file) and plots them when asked.
void samples_and_plot(const std::vector<const Report*>& rows, const std::string& csv,
                      const std::string& png, int n, const std::string& title) {
  if (csv.empty() && png.empty()) return;
  std::string path = csv;
  if (path.empty())
    path =
        (fs::temp_directory_path() / fmt::format("shockfrac_waveform_{}.csv", ::getpid())).string();
  write_samples(path, rows, n);
  std::fflush(stdout);
  if (!png.empty()) {
    plot(path, png, title);
    std::fprintf(stderr, "wrote %s\n", png.c_str());
  }
  if (csv.empty())
    fs::remove(path);
  else
    std::fprintf(stderr, "wrote %s\n", csv.c_str());
}

void run_table(const Args& a) {
  const double d = quantity(a.diameter, core::dim::length, "--diameter");
  const auto profile = radial_profile(a.radial);
  std::vector<Report> rows;
  for (const auto& name : sw::preset_names()) {
    sw::WaveformSpec spec;
    spec.preset = name, spec.scale = a.scale, spec.truncate_tensile = a.truncate;
    rows.push_back(describe(name, sw::make_waveform(spec), d, profile));
  }
  if (a.json) {
    json j = json::array();
    for (const auto& r : rows) j.push_back(to_json(r));
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    print_table(rows);
  }
  std::vector<const Report*> shape_series; // the plot shows SW-A1..A5
  for (const auto& r : rows)
    if (r.name.starts_with("SW-A")) shape_series.push_back(&r);
  samples_and_plot(shape_series, a.csv, a.plot, a.samples,
                   "SW-A1..A5 (Eq. 22, p_max 20 MPa, T 10 us)");
}

void run_waveform(const Args& a) {
  if (a.table) return run_table(a);
  sw::WaveformSpec spec;
  spec.preset = a.preset, spec.trace = a.trace, spec.interpolation = interpolation(a.interpolation);
  spec.alpha = a.alpha, spec.beta = a.beta, spec.t1 = a.t1, spec.scale = a.scale;
  spec.duration = quantity(a.duration, core::dim::time, "--duration");
  spec.p_max = quantity(a.p_max, core::dim::pressure, "--p-max");
  spec.truncate_tensile = a.truncate;
  spec.trace_time_unit = a.time_unit, spec.trace_pressure_unit = a.pressure_unit;
  if (!a.onset.empty() && a.trace.empty()) throw InputError("--onset: needs --trace");
  set_onset(spec, a.onset);
  const std::string name = !a.preset.empty()  ? a.preset
                           : !a.trace.empty() ? fs::path(a.trace).filename().string()
                                              : std::string("eq22");
  const Report r =
      describe(name, sw::make_waveform(spec), quantity(a.diameter, core::dim::length, "--diameter"),
               radial_profile(a.radial));
  if (a.json)
    std::printf("%s\n", to_json(r).dump(2).c_str());
  else
    print_report(r);
  samples_and_plot({&r}, a.csv, a.plot, a.samples, name);
}

// What the user should not miss about a fit: a poor misfit (with its likely causes), no
// convergence.
std::vector<std::string> fit_warnings(const sw::FitResult& fit,
                                      const std::optional<sw::TraceSamples>& samples,
                                      const std::optional<sw::TraceOnset>& onset) {
  std::vector<std::string> w;
  if (!fit.converged)
    w.push_back("the fit did not converge: the parameters below are the last iterate");
  if (!samples || !(fit.rms > sw::fit_misfit_warning_level)) return w;
  std::string why = fmt::format("the rms misfit {:.3g} of p_max exceeds {:g}: Eq. 22 does not "
                                "describe this trace well; check its units and --plot",
                                fit.rms, sw::fit_misfit_warning_level);
  if (!onset) {
    const sw::TraceOnset found = sw::find_onset(*samples);
    if (found.trimmed > 0)
      why += fmt::format("; the rise starts {:.4g} us after the first sample: --onset auto trims "
                         "that baseline",
                         found.baseline * 1e6);
  }
  w.push_back(why);
  return w;
}

void run_fit(const FitArgs& a) {
  const double d = quantity(a.diameter, core::dim::length, "--diameter");
  const auto profile = radial_profile(a.radial);
  sw::FitResult fit;
  std::string source;
  std::optional<sw::TraceSamples> samples;
  std::optional<sw::TraceOnset> onset;
  if (!a.onset.empty() && a.trace.empty()) throw InputError("waveform fit --onset: needs a trace");
  if (!a.trace.empty()) {
    if (!a.tensile_peak.empty() || !a.rise_time.empty() || !a.energy.empty() ||
        !a.zero_crossing.empty())
      throw InputError("waveform fit: give either a trace or target features, not both");
    sw::WaveformSpec spec;
    spec.trace = a.trace, spec.trace_time_unit = a.time_unit,
    spec.trace_pressure_unit = a.pressure_unit;
    set_onset(spec, a.onset);
    const sw::LoadedTrace loaded = sw::load_trace(spec);
    samples = loaded.samples;
    if (loaded.onset) onset = loaded.onset;
    sw::TraceFitOptions opt;
    if (!a.duration.empty()) opt.duration = quantity(a.duration, core::dim::time, "--duration");
    if (!a.p_max.empty()) opt.p_max = quantity(a.p_max, core::dim::pressure, "--p-max");
    fit = sw::fit_trace(*samples, opt);
    source = a.trace;
  } else {
    sw::FeatureTargets t;
    t.duration = quantity(a.duration.empty() ? "10us" : a.duration, core::dim::time, "--duration");
    t.p_max = quantity(a.p_max.empty() ? "20MPa" : a.p_max, core::dim::pressure, "--p-max");
    if (!a.tensile_peak.empty())
      t.p_min = -std::abs(quantity(a.tensile_peak, core::dim::pressure, "--tensile-peak"));
    if (!a.rise_time.empty()) t.t_r = quantity(a.rise_time, core::dim::time, "--rise-time");
    if (!a.zero_crossing.empty())
      t.zero_crossing = quantity(a.zero_crossing, core::dim::time, "--zero-crossing");
    if (!a.energy.empty()) t.E_p = quantity(a.energy, core::dim::energy, "--energy");
    t.diameter = d, t.profile = profile, t.initial.t1 = a.t1;
    fit = sw::fit_features(t);
    source = "target features";
  }
  const Report r =
      describe("fit", sw::Waveform::model(fit.params, fit.duration, fit.p_max), d, profile);
  const std::vector<std::string> warnings = fit_warnings(fit, samples, onset);
  const std::string yaml = yaml_block(fit, source);
  if (a.json) {
    json j = to_json(r);
    j["fit"] = {
        {"source", source},           {"rms", fit.rms},       {"evaluations", fit.evaluations},
        {"converged", fit.converged}, {"warnings", warnings}, {"yaml", yaml}};
    if (onset)
      j["fit"]["onset"] = {{"time", onset->time},
                           {"automatic", onset->automatic},
                           {"trimmed_samples", onset->trimmed},
                           {"trimmed_baseline", onset->baseline},
                           {"baseline_mean", onset->baseline_mean},
                           {"baseline_noise", onset->baseline_noise}};
    std::printf("%s\n", j.dump(2).c_str());
    for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  } else {
    if (onset) std::printf("trace %s: %s\n", source.c_str(), sw::describe(*onset).c_str());
    std::printf("fit of Eq. 22 to %s: %s after %d evaluations, rms misfit %.3g%s\n", source.c_str(),
                fit.converged ? "converged" : "NOT converged", fit.evaluations, fit.rms,
                samples ? " (of p_max)" : "");
    for (const auto& w : warnings) std::printf("warning: %s\n", w.c_str());
    print_report(r);
    std::printf("\n%s", yaml.c_str());
  }
  std::fflush(stdout);
  if (!a.plot.empty()) {
    if (!samples) throw InputError("waveform fit --plot: needs a trace");
    const auto path =
        (fs::temp_directory_path() / fmt::format("shockfrac_fit_{}.csv", ::getpid())).string();
    {
      std::ofstream out(path);
      out << "t_s,trace_Pa,fit_Pa\n";
      for (std::size_t i = 0; i < samples->t.size(); ++i) {
        const double t = samples->t[i] - samples->t.front();
        out << fmt::format("{:.9e},{:.9e},{:.9e}\n", t, samples->p[i], r.w.pressure(t));
      }
    }
    plot(path, a.plot, "Eq. 22 fit to " + fs::path(a.trace).filename().string());
    fs::remove(path);
    std::fprintf(stderr, "wrote %s\n", a.plot.c_str());
  }
}

} // namespace

void add_waveform_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("waveform",
                                 "Incident shock waveforms: features, energy, tables, plots, fits");
  auto args = std::make_shared<Args>();
  auto* preset =
      cmd->add_option("--preset", args->preset, "SW-A1..A5, SW-B1..B8 or em-lithotripter");
  auto* trace =
      cmd->add_option("--trace", args->trace, "CSV trace (time, pressure; units in the header)");
  preset->excludes(trace);
  cmd->add_option("--interpolation", args->interpolation, "Trace interpolation: spline | linear")
      ->capture_default_str();
  std::vector<CLI::Option*> model_options{
      cmd->add_option("--alpha", args->alpha, "Eq. 22 alpha")->capture_default_str(),
      cmd->add_option("--beta", args->beta, "Eq. 22 beta (>= 1)")->capture_default_str(),
      cmd->add_option("--t1", args->t1, "Eq. 22 t1_bar (dimensionless)")->capture_default_str(),
      cmd->add_option("--duration", args->duration, "Duration T (e.g. 10us)")
          ->capture_default_str(),
      cmd->add_option("--p-max", args->p_max, "Peak pressure (e.g. 20MPa)")->capture_default_str()};
  for (auto* o : model_options) o->excludes(preset)->excludes(trace);
  cmd->add_option("--scale", args->scale, "Factor on pressure")->capture_default_str();
  cmd->add_flag("--truncate-tensile", args->truncate,
                "Clip p at 0 from the first zero crossing on");
  cmd->add_option("--diameter", args->diameter, "Disc diameter for E_p (Eq. 20)")
      ->capture_default_str();
  cmd->add_option("--radial-profile", args->radial,
                  "none | lithotripter_focal (weights E_p by g^2)")
      ->capture_default_str();
  cmd->add_option("--onset", args->onset,
                  "Trace onset: auto (the rise above the baseline's noise) or a time (e.g. 1.2us)");
  cmd->add_option("--time-unit", args->time_unit,
                  "Trace time unit when the header has none (s, ms, us, ns)");
  cmd->add_option("--pressure-unit", args->pressure_unit,
                  "Trace pressure unit when the header has none (Pa, kPa, MPa, bar)");
  cmd->add_flag("--json", args->json, "Print one JSON object (SI units)");
  cmd->add_flag("--table", args->table,
                "Table of every preset (SW-A1..A5, SW-B1..B8, em-lithotripter)")
      ->excludes(preset)
      ->excludes(trace);
  cmd->add_option("--csv", args->csv, "Write the sampled waveform (t_s, p_Pa)");
  cmd->add_option("--samples", args->samples, "Uniform samples for --csv and --plot")
      ->capture_default_str();
  cmd->add_option("--plot", args->plot, "Write a PNG plot (scripts/plot_waveform.py)");

  auto* fit = cmd->add_subcommand("fit", "Fit Eq. 22 to a trace, or to target features");
  auto fargs = std::make_shared<FitArgs>();
  fit->add_option("trace", fargs->trace, "CSV trace to fit (least squares on p / p_max)");
  fit->add_option("--duration", fargs->duration,
                  "T (default: the trace's span; 10us for features)");
  fit->add_option("--p-max", fargs->p_max,
                  "Peak pressure: held fixed (default: fitted; 20MPa for features)");
  fit->add_option("--tensile-peak", fargs->tensile_peak,
                  "Target tensile peak (e.g. 11MPa, taken as negative)");
  fit->add_option("--rise-time", fargs->rise_time, "Target rise time t_r (frees t1)");
  fit->add_option("--zero-crossing", fargs->zero_crossing, "Target zero-crossing time");
  fit->add_option("--energy", fargs->energy,
                  "Target E_p (e.g. 40mJ) over --diameter with --radial-profile");
  fit->add_option("--t1", fargs->t1, "t1_bar held when no --rise-time is given")
      ->capture_default_str();
  fit->add_option("--diameter", fargs->diameter, "Disc diameter for E_p")->capture_default_str();
  fit->add_option("--radial-profile", fargs->radial, "none | lithotripter_focal")
      ->capture_default_str();
  fit->add_option("--onset", fargs->onset,
                  "Trace onset: auto (the rise above the baseline's noise) or a time (e.g. 1.2us)");
  fit->add_option("--time-unit", fargs->time_unit, "Trace time unit when the header has none");
  fit->add_option("--pressure-unit", fargs->pressure_unit,
                  "Trace pressure unit when the header has none");
  fit->add_flag("--json", fargs->json, "Print one JSON object (SI units)");
  fit->add_option("--plot", fargs->plot, "Write a PNG of the trace and the fit");
  fit->callback([fargs] { run_fit(*fargs); });

  cmd->callback([fit, args] {
    if (fit->parsed()) return;
    run_waveform(*args);
  });
}

} // namespace shockfrac::app
