// run_model: the time loop, output scheduling, failure handling and the summary of a run.
#include "run/driver.hpp"

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "io/case.hpp"
#include "io/vtk.hpp"
#include "run/case_warnings.hpp"
#include "run/memory_preflight.hpp"
#include "run/output_schedule.hpp"
#include "run/probe_recorder.hpp"
#include "run/provenance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <new>
#include <omp.h>
#include <ostream>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

namespace shockfrac::run {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // ru_maxrss is in KiB on Linux
}

// Refuses to overwrite a previous run unless asked to: nothing a user produced is lost silently.
// A folder the file system refuses is an IOError naming it.
void prepare_output_dir(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(fmt::format("output.dir: '{}' exists and is not a folder", dir.string()));
  if (fs::exists(dir / "summary.json", ec) || fs::exists(dir / "case.resolved.yaml", ec)) {
    if (!overwrite)
      throw InputError(fmt::format("output.dir: '{}' already holds a run; choose another folder "
                                   "(--out DIR) or pass --overwrite to replace it",
                                   dir.string()));
    for (const char* old :
         {"summary.json", "history.csv", "case.resolved.yaml", "log.txt", "fields", "probes"})
      if (fs::remove_all(dir / old, ec); ec)
        throw IOError(fmt::format("cannot remove '{}' of the previous run: {}",
                                  (dir / old).string(), ec.message()));
  }
  io::create_folder(dir / "fields");
  io::create_folder(dir / "probes");
}

std::shared_ptr<spdlog::logger> make_logger(const fs::path& dir, bool echo) {
  std::vector<spdlog::sink_ptr> sinks;
  try {
    sinks.push_back(
        std::make_shared<spdlog::sinks::basic_file_sink_mt>((dir / "log.txt").string(), true));
  } catch (const spdlog::spdlog_ex& e) {
    throw IOError(
        fmt::format("cannot open '{}' for writing: {}", (dir / "log.txt").string(), e.what()));
  }
  if (echo) sinks.push_back(std::make_shared<spdlog::sinks::stderr_sink_mt>());
  auto logger = std::make_shared<spdlog::logger>("shockfrac", sinks.begin(), sinks.end());
  logger->set_pattern("[%H:%M:%S] %v");
  logger->flush_on(spdlog::level::info);
  return logger;
}

class History {
public:
  explicit History(std::vector<std::string> model_columns) : columns_{"t", "dt"} {
    columns_.insert(columns_.end(), model_columns.begin(), model_columns.end());
  }
  void add(double t, double dt, const std::vector<double>& values) {
    rows_.push_back(t);
    rows_.push_back(dt);
    rows_.insert(rows_.end(), values.begin(), values.end());
  }
  void write(const fs::path& path) const {
    io::write_atomically(path, [&](std::ostream& out) {
      for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c];
      out << '\n';
      for (std::size_t r = 0; r < rows_.size(); r += columns_.size()) {
        for (std::size_t c = 0; c < columns_.size(); ++c)
          out << (c ? "," : "") << fmt::format("{:.10g}", rows_[r + c]);
        out << '\n';
      }
    });
  }

private:
  std::vector<std::string> columns_;
  std::vector<double> rows_;
};

} // namespace

RunResult run_model(const io::CaseOptions& options, PhysicsModel& model,
                    const RunControl& control) {
  const auto wall_start = Clock::now();
  const RunStart start = run_start();
  RunResult result;
  result.dir = control.out_dir.empty() ? fs::path(options.output.dir) : control.out_dir;
  prepare_output_dir(result.dir, control.overwrite);
  auto log = make_logger(result.dir, control.echo_log);
  io::write_text_atomically(result.dir / "case.resolved.yaml", io::resolved_case_yaml(options));
  log->info("shockfrac {}: case '{}' ({}), output in {}", SHOCKFRAC_VERSION, options.name,
            to_string(options.geometry), result.dir.string());
  log->info("{}", provenance_line(start));
  if (control.memory_estimate > 0)
    log->info("memory: the preflight estimated a peak of {:.0f} MB",
              control.memory_estimate / 1048576.0);
  for (const auto& w : case_warnings(options)) log->warn("warning: {}", w);

  const double end = options.time.end;
  OutputSchedule snapshots(options.output.every, options.output.at, end, true);
  OutputSchedule history_schedule(options.output.history_every, {}, end, true);
  std::vector<ProbeRecorder> probes;
  for (const auto& p : options.output.probes) probes.emplace_back(p, end);
  History history(model.history_columns());
  std::map<std::string, io::PvdCollection> collections;
  double output_seconds = 0;
  int snapshot_index = 0;
  long steps = 0;
  double last_dt = 0;

  auto write_tables = [&] {
    history.write(result.dir / "history.csv");
    for (const auto& p : probes) p.write(result.dir / "probes");
  };
  auto do_outputs = [&] {
    const auto start = Clock::now();
    for (auto& p : probes) p.record_if_due(model);
    if (options.output.history_every <= 0 || history_schedule.due(model.time()))
      history.add(model.time(), last_dt, model.history_values());
    if (snapshots.due(model.time())) {
      for (const auto& written : model.write_fields(result.dir / "fields", snapshot_index)) {
        auto it = collections
                      .try_emplace(written.collection,
                                   result.dir / "fields" / (written.collection + ".pvd"))
                      .first;
        it->second.add(model.time(), written.file);
      }
      ++snapshot_index;
      write_tables();
    }
    output_seconds += seconds_since(start);
  };

  core::Progress progress(end, control.progress);
  result.completed = true;
  try {
    do_outputs();
    while (model.time() < end * (1 - schedule_tolerance)) {
      const double t = model.time();
      double dt = model.stable_dt();
      if (options.time.dt > 0) {
        if (options.time.dt > dt * (1 + 1e-12))
          throw InputError(
              fmt::format("time.dt: {} s exceeds the stable step {} s", options.time.dt, dt));
        dt = options.time.dt;
      }
      if (!(dt > 0) || !std::isfinite(dt))
        throw NumericalError(fmt::format("the stable time step is {} at t = {} s", dt, t));
      double next_event = std::min(end, snapshots.next_after(t));
      for (const auto& p : probes) next_event = std::min(next_event, p.next_after(t));
      // Reach output times exactly with equal steps (no shortened step every output interval).
      dt = step_to_event(t, dt, next_event);
      model.advance(dt);
      for (const Notice& n : model.take_notices()) {
        if (n.warning)
          log->warn("{}", n.text);
        else
          log->info("{}", n.text);
      }
      last_dt = dt;
      ++steps;
      do_outputs();
      progress.update(model.time(), steps);
      if (const int signal = core::pending_interrupt())
        throw Interrupted(fmt::format("{} received", core::signal_name(signal)), signal);
    }
  } catch (const NumericalError& e) {
    result.completed = false;
    result.message = e.what();
    log->error("run stopped: {}", e.what());
    log->error("the outputs written up to t = {} s are kept", model.time());
  } catch (const Interrupted& e) {
    result.completed = false;
    result.signal = e.signal();
    result.message = fmt::format("{} at t = {} s", e.what(), model.time());
    log->error("run interrupted: {}", result.message);
    log->error("the outputs written up to t = {} s are kept", model.time());
  } catch (const std::bad_alloc&) {
    throw OutOfMemory(fmt::format("out of memory in the time loop at t = {} s, step {} (the "
                                  "outputs written so far are in {})",
                                  model.time(), steps, result.dir.string()));
  }
  progress.finish(model.time(), steps);
  write_tables();

  nlohmann::json& s = result.summary;
  s["case"] = options.name;
  s["geometry"] = std::string(to_string(options.geometry));
  s["shockfrac_version"] = SHOCKFRAC_VERSION;
  s["status"] = result.completed ? "completed" : result.signal ? "interrupted" : "failed";
  if (!result.completed) s["error"] = result.message;
  s["time"] = {{"end", end}, {"reached", model.time()}, {"steps", steps}};
  model.summarize(s);

  const double wall = seconds_since(wall_start);
  const int threads = omp_get_max_threads();
  const TimeShares shares = model.time_shares();
  nlohmann::json perf = {
      {"wall_s", wall}, {"threads", threads}, {"peak_rss_mb", peak_rss_mb()}, {"steps", steps}};
  if (control.memory_estimate > 0) perf["memory_estimate_mb"] = control.memory_estimate / 1048576.0;
  if (model.fluid_cell_stages() > 0)
    perf["ns_per_cell_stage"] = shares.fluid * threads * 1e9 / model.fluid_cell_stages();
  if (model.solid_element_steps() > 0)
    perf["ns_per_element_step"] = shares.solid * threads * 1e9 / model.solid_element_steps();
  const double total = std::max(wall, 1e-300);
  perf["share"] = {{"fluid", shares.fluid / total},
                   {"solid", shares.solid / total},
                   {"intersector", shares.intersector / total},
                   {"load_transfer", shares.load_transfer / total},
                   {"output", output_seconds / total}};
  s["performance"] = perf;
  s["provenance"] = provenance(start, io::resolved_case_yaml(options));
  io::write_text_atomically(result.dir / "summary.json", s.dump(2) + "\n");
  log->info("{} after {} steps, t = {} s, wall {}",
            result.completed ? "completed"
            : result.signal  ? "INTERRUPTED"
                             : "FAILED",
            steps, model.time(), core::Progress::format_duration(wall));
  return result;
}

RunResult run_case(const io::CaseOptions& options, const RunControl& control) {
  // Issue 19: refuse before any large allocation a case the memory cannot hold.
  const MemoryEstimate need = estimate_memory(options);
  if (!control.force) refuse_if_too_large(need, available_memory());
  std::unique_ptr<PhysicsModel> model;
  try {
    model = make_model(options);
  } catch (const std::bad_alloc&) {
    throw OutOfMemory(fmt::format("out of memory while building the model (fluid arrays, solid "
                                  "mesh); {}",
                                  memory_line(need)));
  }
  RunControl with_estimate = control;
  with_estimate.memory_estimate = need.total();
  return run_model(options, *model, with_estimate);
}

} // namespace shockfrac::run
