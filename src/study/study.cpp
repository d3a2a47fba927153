// run_study: resolve every point, skip finished ones, run the rest in parallel, collect the CSV.
#include "study/study.hpp"

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "io/case.hpp"
#include "io/run_inputs.hpp"
#include "study/ensemble.hpp"
#include "study/process_pool.hpp"

#include <algorithm>
#include <csignal>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <thread>

namespace shockfrac::study {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csv_value(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number()) return fmt::format("{:.10g}", v.get<double>());
  if (v.is_string()) return csv_cell(v.get<std::string>());
  return csv_cell(v.dump());
}

const char* status_name(RunStatus s) {
  switch (s) {
  case RunStatus::skipped:
    return "skipped";
  case RunStatus::completed:
    return "completed";
  case RunStatus::failed:
    return "failed";
  case RunStatus::interrupted:
    return "interrupted";
  case RunStatus::not_run:
    return "not run";
  }
  return "failed";
}

// The status column of study.csv: a skipped run is a completed one.
const char* csv_status(RunStatus s) {
  return s == RunStatus::skipped ? "completed" : status_name(s);
}

// A run stopped by SIGINT or SIGTERM: its exit code 130/143, killed by the signal before its
// handler was in place, or a summary that says so.
bool was_interrupted(int exit_code, const nlohmann::json& summary) {
  const bool by_signal = exit_code == 128 + SIGINT || exit_code == 128 + SIGTERM ||
                         exit_code == -SIGINT || exit_code == -SIGTERM;
  return by_signal || (summary.is_object() && summary.value("status", "") == "interrupted");
}

void write_csv(const StudyOptions& options, const StudyReport& report) {
  io::write_atomically(report.csv, [&](std::ostream& out) {
    out << "run,status";
    for (const auto& v : options.vary) out << ',' << csv_cell(v.key);
    for (const auto& c : summary_columns()) out << ',' << c;
    out << ",message\n";
    for (const auto& r : report.runs) {
      out << r.point.index << ',' << csv_status(r.status);
      for (const auto& [key, value] : r.point.values) out << ',' << csv_cell(value);
      for (const auto& c : summary_columns()) out << ',' << csv_value(summary_value(r.summary, c));
      out << ',' << csv_cell(r.message) << '\n';
    }
    for (const auto& e : ensemble_rows(options, report)) { // physics.md 6.5: over the seeds
      out << e.statistic << ",ensemble";
      for (const auto& value : e.values) out << ',' << csv_cell(value);
      for (const auto& v : e.column) out << ',' << (v ? fmt::format("{:.10g}", *v) : "");
      out << ',' << fmt::format("{} specimens", e.members) << '\n';
    }
  });
}

void write_plots(const StudyOptions& options, const StudyReport& report, const PlotRunner& plotter,
                 std::FILE* log) {
  for (std::size_t i = 0; i < options.plots.size(); ++i) {
    const auto& plot = options.plots[i];
    const fs::path png = report.csv.parent_path() / fmt::format("plot_{}.png", i + 1);
    std::vector<std::string> arguments{report.csv.string(), "--x", plot.x, "--out", png.string()};
    for (const auto& y : plot.y) arguments.insert(arguments.end(), {"--y", y});
    if (plotter("plot_study.py", arguments))
      std::fprintf(log, "study: plot %s\n", png.c_str());
    else
      std::fprintf(log, "study: the plot %s failed (see the message above)\n", png.c_str());
  }
}

} // namespace

const std::vector<std::string>& summary_columns() {
  static const std::vector<std::string> columns{"damage.D_avg",
                                                "damage.D_max",
                                                "stress.sigma_max.value",
                                                "stress.sigma_max.time",
                                                "fracture.occurred",
                                                "fracture.first_time",
                                                "fracture.location_x",
                                                "fracture.eroded",
                                                "fracture.area",
                                                "fracture.first_shot",
                                                "energy.E_p",
                                                "energy.E_p_tensile",
                                                "energy.E_T",
                                                "energy.E_T_estimate",
                                                "energy.efficiency",
                                                "shock.p_max",
                                                "shock.p_min",
                                                "fluid.cavitation.clipped_cell_stages",
                                                "fluid.cavitation.energy_added",
                                                "performance.wall_s"};
  return columns;
}

nlohmann::json summary_value(const nlohmann::json& summary, const std::string& path) {
  const nlohmann::json* node = &summary;
  std::stringstream parts(path);
  for (std::string key; std::getline(parts, key, '.');) {
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
  }
  return *node;
}

std::vector<StudyPoint> study_points(const StudyOptions& options) {
  std::size_t count = options.zip ? options.vary.front().values.size() : 1;
  if (!options.zip)
    for (const auto& v : options.vary) count *= v.values.size();
  std::vector<StudyPoint> points;
  for (std::size_t n = 0; n < count; ++n) {
    StudyPoint p;
    p.index = static_cast<int>(n);
    std::size_t rest = n;
    std::vector<std::size_t> pick(options.vary.size());
    for (std::size_t k = options.vary.size(); k-- > 0;) {
      const std::size_t size = options.vary[k].values.size();
      pick[k] = options.zip ? n : rest % size;
      rest /= options.zip ? 1 : size;
    }
    p.overrides = options.set;
    for (std::size_t k = 0; k < options.vary.size(); ++k) {
      const auto& value = options.vary[k].values[pick[k]];
      p.values.emplace_back(options.vary[k].key, value);
      p.overrides.push_back(options.vary[k].key + "=" + value);
    }
    p.folder = options.dir / "runs" / fmt::format("{:03d}", n);
    p.overrides.push_back("output.dir=" + p.folder.string());
    points.push_back(std::move(p));
  }
  return points;
}

StudyReport run_study(const StudyOptions& options, const StudyHost& host, std::FILE* log) {
  StudyReport report;
  report.csv = options.dir / "study.csv";
  fs::create_directories(options.dir / "runs");
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = options.jobs > 0 ? options.jobs : cores;
  const int threads_per_run = std::max(1, cores / jobs);

  std::vector<Command> commands;
  std::vector<std::size_t> command_run;
  for (const auto& point : study_points(options)) {
    RunOutcome outcome{point, RunStatus::failed, "", nullptr};
    std::string resolved;
    try {
      resolved =
          io::resolved_case_yaml(io::with_run_inputs(io::load_case(options.base, point.overrides)));
    } catch (const InputError& e) {
      outcome.message = e.what();
      std::fprintf(log, "study: run %03d refused: %s\n", point.index, e.what());
      report.runs.push_back(outcome);
      continue;
    }
    const fs::path summary = point.folder / "summary.json";
    if (fs::exists(summary) && read_file(point.folder / "case.resolved.yaml") == resolved) {
      auto json = nlohmann::json::parse(read_file(summary), nullptr, false);
      if (!json.is_discarded() && json.value("status", "") == "completed") {
        outcome.status = RunStatus::skipped;
        outcome.summary = json;
        report.runs.push_back(outcome);
        continue;
      }
    }
    outcome.status = RunStatus::not_run; // until it has run
    outcome.message = "not run: the study was interrupted first";
    Command c;
    c.argv = host.launch({options.base, point.overrides, point.folder});
    c.log = options.dir / "runs" / fmt::format("{:03d}.log", point.index);
    c.environment = {fmt::format("OMP_NUM_THREADS={}", threads_per_run)};
    commands.push_back(std::move(c));
    command_run.push_back(report.runs.size());
    report.runs.push_back(outcome);
  }
  std::fprintf(log, "study '%s': %zu runs, %zu to run (%d at a time), %zu already done\n",
               options.name.c_str(), report.runs.size(), commands.size(), jobs,
               static_cast<std::size_t>(
                   std::count_if(report.runs.begin(), report.runs.end(), [](const RunOutcome& r) {
                     return r.status == RunStatus::skipped;
                   })));
  const auto on_done = [&](std::size_t i, int exit_code) {
    RunOutcome& r = report.runs[command_run[i]];
    r.message.clear();
    const fs::path summary = r.point.folder / "summary.json";
    if (fs::exists(summary)) r.summary = nlohmann::json::parse(read_file(summary), nullptr, false);
    if (exit_code == 0 && r.summary.is_object() && r.summary.value("status", "") == "completed") {
      r.status = RunStatus::completed;
    } else if (was_interrupted(exit_code, r.summary)) {
      r.status = RunStatus::interrupted;
      r.message = fmt::format("interrupted (exit code {}); runs again on resume", exit_code);
      if (!r.summary.is_object()) r.summary = nullptr;
    } else {
      r.status = RunStatus::failed;
      const std::string error = r.summary.is_object() ? r.summary.value("error", "") : "";
      r.message = exit_code == -127 ? "could not start " + commands[i].argv.front()
                  : error.empty()
                      ? fmt::format("exit code {}; see {}", exit_code, commands[i].log.string())
                      : fmt::format("{}; see {}", error, commands[i].log.string());
      if (!r.summary.is_object()) r.summary = nullptr;
    }
    std::fprintf(log, "study: run %03d %s\n", r.point.index, status_name(r.status));
    std::fflush(log);
  };
  report.signal = run_commands(commands, jobs, on_done, host.interrupted);
  for (const auto& r : report.runs) {
    switch (r.status) {
    case RunStatus::completed:
      ++report.completed;
      break;
    case RunStatus::skipped:
      ++report.skipped;
      break;
    case RunStatus::failed:
      ++report.failed;
      break;
    case RunStatus::interrupted:
      ++report.interrupted;
      break;
    case RunStatus::not_run:
      ++report.not_run;
      break;
    }
  }
  write_csv(options, report);
  if (report.signal) {
    std::fprintf(log,
                 "study: interrupted by %s: %d completed, %d skipped (unchanged), %d failed, %d "
                 "interrupted, %d not run; partial %s\n",
                 core::signal_name(report.signal), report.completed, report.skipped, report.failed,
                 report.interrupted, report.not_run, report.csv.c_str());
    return report;
  }
  write_plots(options, report, host.plot, log);
  std::fprintf(log, "study: %d completed, %d skipped (unchanged), %d failed; %s\n",
               report.completed, report.skipped, report.failed, report.csv.c_str());
  return report;
}

} // namespace shockfrac::study
