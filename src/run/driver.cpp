// run_model: the time loop, output scheduling, failure handling and the summary of a run.
#include "run/driver.hpp"

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "io/case.hpp"
#include "io/run_inputs.hpp"
#include "io/vtk.hpp"
#include "par/communicator.hpp"
#include "run/case_warnings.hpp"
#include "run/checkpoints.hpp"
#include "run/fluid_partition.hpp"
#include "run/memory_preflight.hpp"
#include "run/output_schedule.hpp"
#include "run/probe_recorder.hpp"
#include "run/provenance.hpp"
#include "run/trace_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <map>
#include <new>
#include <omp.h>
#include <optional>
#include <ostream>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

namespace shockfrac::run {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// design.md 6: on several ranks, rank 0 writes the run's tables, log and summary; every rank
// takes part in the collective steps (time step, probes, totals, field pieces).
bool writes_tables() {
  return par::Communicator::world().root();
}
int ranks() {
  return par::Communicator::world().size();
}

/// Rank 0's `value` on every rank (collective; nothing to do on one rank).
void share_from_root(nlohmann::json& value) {
  const par::Communicator& comm = par::Communicator::world();
  if (comm.size() == 1) return;
  std::vector<std::uint8_t> bytes =
      comm.root() ? nlohmann::json::to_cbor(value) : std::vector<std::uint8_t>{};
  comm.broadcast(bytes);
  if (!comm.root()) value = nlohmann::json::from_cbor(bytes);
}

/// How a run on several ranks is split (a checkpoint's manifest records it); null on one rank.
nlohmann::json run_decomposition(const io::CaseOptions& options) {
  if (ranks() == 1 || !options.has_fluid) return nullptr;
  const FluidPartition p = partition_fluid(options, ranks());
  return {{"fluid_cells", p.cells}, {"fluid_boxes", p.dims}};
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // ru_maxrss is in KiB on Linux
}

// A run that never finished (no summary, or one with status interrupted): its folder is replaced
// without --overwrite (issue 21), as nothing in it is a result.
bool holds_unfinished_run(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return true;
  const auto summary = nlohmann::json::parse(in, nullptr, false);
  return summary.is_object() && summary.value("status", "") == "interrupted";
}

// Refuses to overwrite a previous run unless asked to: nothing a user produced is lost silently.
// A folder the file system refuses is an IOError naming it.
void prepare_output_dir(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(fmt::format("output.dir: '{}' exists and is not a folder", dir.string()));
  if (fs::exists(dir / "summary.json", ec) || fs::exists(dir / "case.resolved.yaml", ec)) {
    if (!overwrite && !holds_unfinished_run(dir))
      throw InputError(fmt::format("output.dir: '{}' already holds a run; choose another folder "
                                   "(--out DIR) or pass --overwrite to replace it{}",
                                   dir.string(),
                                   fs::exists(dir / "checkpoint", ec)
                                       ? " (or shockfrac run --restart DIR to continue it)"
                                       : ""));
    for (const char* old : {"summary.json", "history.csv", "case.resolved.yaml", "log.txt",
                            "fields", "probes", "checkpoint"})
      if (fs::remove_all(dir / old, ec); ec)
        throw IOError(fmt::format("cannot remove '{}' of the previous run: {}",
                                  (dir / old).string(), ec.message()));
  }
  io::create_folder(dir / "fields");
  io::create_folder(dir / "probes");
}

std::shared_ptr<spdlog::logger> make_logger(const fs::path& dir, bool echo, bool append) {
  if (!writes_tables())
    return std::make_shared<spdlog::logger>("shockfrac",
                                            std::make_shared<spdlog::sinks::null_sink_mt>());
  std::vector<spdlog::sink_ptr> sinks;
  try {
    sinks.push_back(
        std::make_shared<spdlog::sinks::basic_file_sink_mt>((dir / "log.txt").string(), !append));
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

/// history.csv: t, dt and the model's columns; a shot sequence adds the shot first (the time axis
/// restarts within each shot, physics.md 6.4); output.history_memory adds the peak RSS so far.
class History {
public:
  History(std::vector<std::string> model_columns, bool shots, bool memory = false)
      : shots_(shots), memory_(memory) {
    if (shots_) columns_.push_back("shot");
    columns_.insert(columns_.end(), {"t", "dt"});
    columns_.insert(columns_.end(), model_columns.begin(), model_columns.end());
    if (memory_) columns_.push_back("peak_rss_MB");
  }
  void set_shot(int shot) { shot_ = shot; }
  /// Checkpoint (physics.md 6.6): the rows so far.
  const std::vector<double>& values() const { return rows_; }
  void restore(std::vector<double> rows) { rows_ = std::move(rows); }
  void add(double t, double dt, const std::vector<double>& values) {
    if (shots_) rows_.push_back(shot_);
    rows_.push_back(t);
    rows_.push_back(dt);
    rows_.insert(rows_.end(), values.begin(), values.end());
    if (memory_) rows_.push_back(peak_rss_mb());
  }
  void write(const fs::path& path) const {
    if (!writes_tables()) return;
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
  bool shots_, memory_;
  int shot_ = 1;
  std::vector<std::string> columns_;
  std::vector<double> rows_;
};

/// What a run writes into its folder, shared by the shots of a sequence.
struct RunOutputs {
  RunStart start; // when and on what the run started (provenance)
  fs::path dir;
  std::shared_ptr<spdlog::logger> log;
  double output_seconds = 0;
  std::unique_ptr<Checkpoints> checkpoints;
  Clock::time_point wall_start = Clock::now(); // this process's
  double wall_before = 0; // wall seconds of the processes before a restart, up to its checkpoint
  /// The run's wall seconds so far, over every process that continued it.
  double wall_seconds() const { return wall_before + seconds_since(wall_start); }
};

/// A checkpoint to continue from (physics.md 6.6): its state and the shot it was written in.
struct Resume {
  core::StateArchive archive;
  int shot = 1;
};

/// Adds the state of the loops around a shot (the shot sequence's) to a checkpoint.
using SaveOuter = std::function<void(core::StateArchive&)>;

struct ShotOutcome {
  bool completed = true;
  int signal = 0; // SIGINT or SIGTERM that stopped it
  std::string message;
  long steps = 0;
};

/// The time loop of one shot (the whole run when there is one): steps `model` to time.end with
/// its snapshots into `fields`, its probes into `probes` and its rows into `history`.
/// `resume`: continue from a checkpoint written in this shot (the model restored already).
ShotOutcome run_shot(const io::CaseOptions& options, PhysicsModel& model, const RunControl& control,
                     RunOutputs& out, const fs::path& fields, const fs::path& probe_dir,
                     History& history, const std::string& label, int shot_number,
                     const core::StateArchive* resume, const SaveOuter& save_outer) {
  const double end = options.time.end;
  OutputSchedule snapshots(options.output.every, options.output.at, end, true);
  OutputSchedule history_schedule(options.output.history_every, {}, end, true);
  std::vector<ProbeRecorder> probes;
  for (const auto& p : options.output.probes) probes.emplace_back(p, end);
  std::map<std::string, io::PvdCollection> collections;
  nlohmann::json snapshot_list = nlohmann::json::array(); // [collection, time, file] (checkpoint)
  int snapshot_index = 0;
  ShotOutcome shot;
  double last_dt = 0;
  auto add_to_collection = [&](const std::string& collection, double t, const std::string& file) {
    if (writes_tables())
      collections.try_emplace(collection, fields / (collection + ".pvd"))
          .first->second.add(t, file);
    snapshot_list.push_back({collection, t, file});
  };

  auto write_tables = [&] {
    history.write(out.dir / "history.csv");
    if (writes_tables())
      for (const auto& p : probes) p.write(probe_dir);
  };
  auto do_outputs = [&] {
    const auto start = Clock::now();
    std::vector<ProbeRecorder*> recorders;
    for (auto& p : probes) recorders.push_back(&p);
    ProbeRecorder::record_due(recorders, model); // one collective for every probe due now
    if (options.output.history_every <= 0 || history_schedule.due(model.time()))
      history.add(model.time(), last_dt, model.history_values());
    if (snapshots.due(model.time())) {
      for (const auto& written : model.write_fields(fields, snapshot_index))
        add_to_collection(written.collection, model.time(), written.file);
      ++snapshot_index;
      write_tables();
    }
    out.output_seconds += seconds_since(start);
  };

  // Checkpoint (physics.md 6.6): at a step boundary, after the outputs due at that time.
  auto save_loop = [&](core::StateArchive& a) {
    a.put_text("run.shot_loop", nlohmann::json{{"snapshot_index", snapshot_index},
                                               {"snapshots", snapshot_list},
                                               {"steps", shot.steps}}
                                    .dump());
    a.put_value("run.last_dt", last_dt);
    a.put_value("run.output_seconds", out.output_seconds);
    a.put_value("run.wall_s", out.wall_seconds());
    a.put("run.history", history.values());
    for (const auto& p : probes) a.put("run.probe." + p.name(), p.values());
  };
  auto checkpoint = [&](const char* why) {
    const auto start = Clock::now();
    core::StateArchive a;
    a.put_value("run.shot", shot_number);
    model.save_state(a);
    save_loop(a);
    if (save_outer) save_outer(a);
    SolidLayout solid = model.solid_layout();
    if (solid.kind == "replicated") solid.shared.push_back("run.carried."); // the whole body's
    const auto written =
        out.checkpoints->write(std::move(a), model.time(), shot.steps, shot_number, solid);
    out.log->info("checkpoint {} at t = {} s, step {} ({}): {:.1f} MB in {:.3f} s",
                  written.manifest.filename().string(), model.time(), shot.steps, why,
                  written.bytes / 1048576.0, seconds_since(start));
  };
  if (resume) {
    const auto loop = nlohmann::json::parse(resume->text("run.shot_loop"));
    snapshot_index = loop.at("snapshot_index").get<int>();
    shot.steps = loop.at("steps").get<long>();
    for (const auto& e : loop.at("snapshots"))
      add_to_collection(e.at(0).get<std::string>(), e.at(1).get<double>(),
                        e.at(2).get<std::string>());
    resume->get_value("run.last_dt", last_dt);
    resume->get_value("run.output_seconds", out.output_seconds);
    std::vector<double> rows;
    resume->get("run.history", rows);
    history.restore(std::move(rows));
    for (auto& p : probes) {
      std::vector<double> probe_rows;
      resume->get("run.probe." + p.name(), probe_rows);
      p.restore(std::move(probe_rows), model.time());
    }
    snapshots.skip_through(model.time());
    history_schedule.skip_through(model.time());
  }
  out.checkpoints->resume_after(model.time()); // each shot of a sequence from its own t = 0

  core::Progress progress(end, writes_tables() ? control.progress : core::Progress::Mode::quiet,
                          stderr, label);
  progress.resume_from(model.time(), shot.steps); // a restart: rate and ETA from here
  try {
    if (!resume) do_outputs();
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
          out.log->warn("{}", n.text);
        else
          out.log->info("{}", n.text);
      }
      last_dt = dt;
      ++shot.steps;
      do_outputs();
      progress.update(model.time(), shot.steps);
      int signal = core::pending_interrupt();
      bool due = out.checkpoints->due(model.time());
      if (ranks() > 1) { // every rank stops and checkpoints at the same step: one reduction
        const int agreed = int(par::Communicator::world().max(2.0 * signal + due));
        signal = agreed / 2;
        due = agreed % 2 != 0;
      }
      if (signal)
        checkpoint(core::signal_name(signal));
      else if (due)
        checkpoint("output.checkpoint");
      if (signal) throw Interrupted(fmt::format("{} received", core::signal_name(signal)), signal);
    }
  } catch (const NumericalError& e) {
    shot.completed = false;
    shot.message = e.what();
    out.log->error("run stopped: {}", e.what());
    out.log->error("the outputs written up to t = {} s are kept", model.time());
  } catch (const Interrupted& e) {
    shot.completed = false;
    shot.signal = e.signal();
    shot.message = fmt::format("{} at t = {} s", e.what(), model.time());
    out.log->error("run interrupted: {}", shot.message);
    out.log->error("the outputs written up to t = {} s are kept", model.time());
  } catch (const std::bad_alloc&) {
    throw OutOfMemory(fmt::format("out of memory in the time loop at t = {} s, step {} (the "
                                  "outputs written so far are in {})",
                                  model.time(), shot.steps, out.dir.string()));
  }
  progress.finish(model.time(), shot.steps);
  write_tables();
  return shot;
}

/// The run folder, its log and case files; `restart`: the checkpoint a restart continues from
/// (the folder is kept, the log appended to).
RunOutputs open_outputs(const io::CaseOptions& options, const RunControl& control,
                        const LoadedCheckpoint* restart = nullptr) {
  refuse_impossible_case(options); // before anything is written
  RunOutputs out;
  out.start = run_start();
  if (restart && restart->archive.contains("run.wall_s")) // not in checkpoints before session 12
    restart->archive.get_value("run.wall_s", out.wall_before);
  out.dir = control.out_dir.empty() ? fs::path(options.output.dir) : control.out_dir;
  // Every rank writes its checkpoint file; rank 0 the manifest (design.md 6).
  auto checkpoints = std::make_unique<Checkpoints>(
      options.output.checkpoint, out.dir, checkpoint_case_hash(options),
      restart ? restart->index + 1 : 0, run_decomposition(options));
  if (!writes_tables()) { // rank 0 prepares the folder; the others write their pieces
    par::Communicator::world().barrier();
    out.log = make_logger(out.dir, false, false);
    out.checkpoints = std::move(checkpoints);
    return out;
  }
  if (restart) {
    io::create_folder(out.dir / "fields");
    io::create_folder(out.dir / "probes");
  } else {
    prepare_output_dir(out.dir, control.overwrite);
  }
  if (ranks() > 1) par::Communicator::world().barrier();
  out.log = make_logger(out.dir, control.echo_log, restart != nullptr);
  if (restart)
    out.log->info("restart from {} (t = {} s, step {}, shot {})", restart->manifest_path.string(),
                  restart->manifest.value("time", 0.0), restart->manifest.value("step", 0L),
                  restart->manifest.value("shot", 1));
  if (restart && !restart->build_difference.empty())
    out.log->warn("warning: {}; the restart continues, but need not be bit for bit",
                  restart->build_difference);
  out.checkpoints = std::move(checkpoints);
  io::copy_run_inputs(options, out.dir); // traces and meshes, so the resolved case runs again
  io::write_text_atomically(out.dir / "case.resolved.yaml",
                            io::resolved_case_yaml(io::with_run_inputs(options)));
  out.log->info("shockfrac {}: case '{}' ({}), output in {}", SHOCKFRAC_VERSION, options.name,
                to_string(options.geometry), out.dir.string());
  out.log->info("{}", provenance_line(out.start));
  if (control.memory_estimate > 0)
    out.log->info("memory: the preflight estimated a peak of {:.0f} MB, up to {:.0f} MB while a "
                  "checkpoint is written",
                  control.memory_estimate / 1048576.0, control.memory_with_checkpoint / 1048576.0);
  for (const auto& line : trace_report(options)) out.log->info("{}", line);
  for (const auto& w : case_warnings(options)) out.log->warn("warning: {}", w);
  return out;
}

/// The closing line's fracture result (issue 21): "; fractured: ..." or "; no fracture ...".
std::string fracture_result(const nlohmann::json& s) {
  if (!s.contains("fracture")) return "";
  const auto& f = s["fracture"];
  if (!f.value("occurred", false))
    return fmt::format("; no fracture (D_max {:.3g})", s["damage"].value("D_max", 0.0));
  const std::string shot = f.contains("first_shot") && !f["first_shot"].is_null()
                               ? fmt::format(" in shot {}", f["first_shot"].get<int>())
                               : std::string();
  return fmt::format("; fractured{}: first erosion at {:.4g} us, location x = {:.4g} mm, {} "
                     "elements eroded",
                     shot, f["first_time"].get<double>() * 1e6, f["location_x"].get<double>() * 1e3,
                     f["eroded"].get<long>());
}

/// The summary's common blocks, the model's, and the performance block; written last.
void finish_summary(const io::CaseOptions& options, const RunControl& control,
                    const PhysicsModel& model, RunResult& result, const RunOutputs& out, long steps,
                    const TimeShares& shares, double cell_stages, double element_steps,
                    const std::function<void(nlohmann::json&)>& add) {
  nlohmann::json& s = result.summary;
  s["case"] = options.name;
  s["geometry"] = std::string(to_string(options.geometry));
  s["shockfrac_version"] = SHOCKFRAC_VERSION;
  s["status"] = result.completed ? "completed" : result.signal ? "interrupted" : "failed";
  if (!result.completed) s["error"] = result.message;
  s["time"] = {{"end", options.time.end}, {"reached", model.time()}, {"steps", steps}};
  model.summarize(s);
  share_from_root(s); // a partitioned solid's blocks are rank 0's
  if (add) add(s);

  // The whole run's wall time, as the model's counters (restored from a checkpoint) span it.
  const double wall = out.wall_seconds();
  const int threads = omp_get_max_threads();
  nlohmann::json perf = {
      {"wall_s", wall}, {"threads", threads}, {"peak_rss_mb", peak_rss_mb()}, {"steps", steps}};
  if (out.wall_before > 0) perf["wall_s_since_restart"] = seconds_since(out.wall_start);
  if (s.contains("performance")) perf.update(s["performance"]); // the model's (ranks, halo)
  if (control.memory_estimate > 0) {
    perf["memory_estimate_mb"] = control.memory_estimate / 1048576.0;
    perf["memory_estimate_checkpoint_mb"] = control.memory_with_checkpoint / 1048576.0;
  }
  if (cell_stages > 0) perf["ns_per_cell_stage"] = shares.fluid * threads * 1e9 / cell_stages;
  if (element_steps > 0) perf["ns_per_element_step"] = shares.solid * threads * 1e9 / element_steps;
  const double total = std::max(wall, 1e-300);
  perf["share"] = {{"fluid", shares.fluid / total},
                   {"solid", shares.solid / total},
                   {"intersector", shares.intersector / total},
                   {"load_transfer", shares.load_transfer / total},
                   {"output", out.output_seconds / total}};
  if (perf.contains("halo_s")) {
    perf["share"]["halo"] = perf["halo_s"].get<double>() / total;
    perf["share"]["halo_wait"] = perf["halo_wait_s"].get<double>() / total;
  }
  if (perf.contains("load_exchange_s"))
    perf["share"]["load_exchange"] = perf["load_exchange_s"].get<double>() / total;
  s["performance"] = perf;
  s["provenance"] = provenance(out.start, io::resolved_case_yaml(options));
  if (writes_tables()) io::write_text_atomically(result.dir / "summary.json", s.dump(2) + "\n");
  out.log->info("{} after {} steps, t = {} s, wall {}{}",
                result.completed ? "completed"
                : result.signal  ? "INTERRUPTED"
                                 : "FAILED",
                steps, model.time(), core::Progress::format_duration(wall), fracture_result(s));
}

/// One shot's entry of summary.shots (physics.md 6.4), from that shot's model summary.
nlohmann::json shot_entry(int shot, const ShotOutcome& outcome, const nlohmann::json& s) {
  const auto& f = s["fracture"];
  return {{"shot", shot},
          {"status", outcome.completed ? "completed"
                     : outcome.signal  ? "interrupted"
                                       : "failed"},
          {"steps", outcome.steps},
          {"D_avg", s["damage"]["D_avg"]},
          {"D_max", s["damage"]["D_max"]},
          {"eroded", f["eroded"]}, // so far, with the earlier shots
          {"fracture",
           {{"occurred", f["occurred"]},
            {"first_time", f["first_time"]},
            {"first_position", f["first_position"]},
            {"location_x", f["location_x"]}}},
          {"largest_crack", f["largest_crack"]},
          {"sigma_max", s["stress"]["sigma_max"]},
          {"W_in", s["energy"]["W_in"]}};
}

/// A sequence of identical shots (physics.md 6.4): each a fresh model (new incident wave, solid
/// at rest) that inherits the damage and the erosion of the one before.
/// `restart`: continue from this checkpoint (written in shot restart->shot).
RunResult run_shots(const io::CaseOptions& options, const RunControl& control,
                    const LoadedCheckpoint* restart) {
  RunResult result;
  RunOutputs out = open_outputs(options, control, restart);
  result.dir = out.dir;
  const int count = options.shots.count;
  std::optional<solid::DamageHistory> carried;
  nlohmann::json shots = nlohmann::json::array(), first_fracture;
  std::vector<double> d_avg, eroded;
  long steps = 0;
  TimeShares shares;
  double cell_stages = 0, element_steps = 0;
  std::optional<int> first_shot;
  int first = 1;
  if (restart) { // the sequence's state before the shot the checkpoint was written in
    const core::StateArchive& a = restart->archive;
    first = a.value<int>("run.shot");
    const auto seq = nlohmann::json::parse(a.text("run.sequence"));
    shots = seq.at("shots");
    first_fracture = seq.at("first_fracture");
    d_avg = seq.at("D_avg").get<std::vector<double>>();
    eroded = seq.at("eroded").get<std::vector<double>>();
    steps = seq.at("steps").get<long>();
    if (!seq.at("first_shot").is_null()) first_shot = seq.at("first_shot").get<int>();
    a.get_value("run.shares", shares);
    a.get_value("run.cell_stages", cell_stages);
    a.get_value("run.element_steps", element_steps);
    if (a.value<std::uint8_t>("run.carried.present")) {
      carried.emplace();
      a.get("run.carried.D", carried->D);
      a.get("run.carried.removed", carried->removed);
    }
  }
  std::unique_ptr<PhysicsModel> model = make_model(options, carried ? &*carried : nullptr);
  History history(model->history_columns(), true, options.output.history_memory);
  auto save_sequence = [&](core::StateArchive& a) {
    a.put_text(
        "run.sequence",
        nlohmann::json{{"shots", shots},
                       {"first_fracture", first_fracture},
                       {"D_avg", d_avg},
                       {"eroded", eroded},
                       {"steps", steps},
                       {"first_shot", first_shot ? nlohmann::json(*first_shot) : nlohmann::json()}}
            .dump());
    a.put_value("run.shares", shares);
    a.put_value("run.cell_stages", cell_stages);
    a.put_value("run.element_steps", element_steps);
    a.put_value<std::uint8_t>("run.carried.present", carried.has_value());
    if (carried) {
      a.put("run.carried.D", carried->D);
      a.put("run.carried.removed", carried->removed);
    }
  };
  result.completed = true;
  for (int k = first; k <= count; ++k) {
    const bool resumed = restart && k == first;
    if (k > first) {
      model.reset();                                              // one shot's memory at a time
      model = make_model(options, carried ? &*carried : nullptr); // partitioned: rank 0's
    }
    if (resumed) {
      check_solid_layout(*restart, model->solid_layout());
      model->restore_state(restart->archive);
    }
    out.log->info("shot {} of {}{}", k, count, resumed ? " (continued)" : "");
    history.set_shot(k);
    const std::string tag = fmt::format("shot_{:02d}", k);
    fs::create_directories(out.dir / "fields" / tag);
    fs::create_directories(out.dir / "probes" / tag);
    const ShotOutcome shot =
        run_shot(options, *model, control, out, out.dir / "fields" / tag, out.dir / "probes" / tag,
                 history, fmt::format("shot {}/{}", k, count), k,
                 resumed ? &restart->archive : nullptr, save_sequence);
    steps += shot.steps;
    shares += model->time_shares();
    cell_stages += model->fluid_cell_stages(), element_steps += model->solid_element_steps();
    nlohmann::json s;
    model->summarize(s);
    share_from_root(s); // a partitioned solid's summary is rank 0's; the loop decides on it
    shots.push_back(shot_entry(k, shot, s));
    d_avg.push_back(s["damage"]["D_avg"].get<double>());
    eroded.push_back(s["fracture"]["eroded"].get<double>());
    if (!first_shot && s["fracture"]["occurred"].get<bool>()) {
      first_shot = k;
      first_fracture = s;
    }
    if (!shot.completed) {
      result.completed = false;
      result.signal = shot.signal;
      result.message = fmt::format("shot {}: {}", k, shot.message);
      break;
    }
    if (first_shot && options.shots.stop_at_fracture) {
      out.log->info("shot {} fractured the body: the sequence stops (shots.stop_at_fracture)", k);
      break;
    }
    carried = model->damage_history();
  }
  const int done = static_cast<int>(shots.size());
  finish_summary(
      options, control, *model, result, out, steps, shares, cell_stages, element_steps,
      [&](nlohmann::json& s) {
        s["shots"] = shots;
        s["time"]["shots"] = done;
        s["damage"]["D_avg_after_shot"] = d_avg;
        auto& f = s["fracture"];
        f["eroded_after_shot"] = eroded;
        f["occurred"] = first_shot.has_value();
        f["first_shot"] = first_shot ? nlohmann::json(*first_shot) : nlohmann::json();
        // The sequence's first fracture is that of the first shot that eroded.
        for (const char* key : {"first_time", "first_position", "location_x", "critical_zone"})
          f[key] = first_shot ? first_fracture["fracture"][key] : nlohmann::json();
      });
  return result;
}

/// One shot, from the start or (`restart`) from a checkpoint restored into `model`.
RunResult run_single(const io::CaseOptions& options, PhysicsModel& model, const RunControl& control,
                     const LoadedCheckpoint* restart) {
  RunResult result;
  RunOutputs out = open_outputs(options, control, restart);
  result.dir = out.dir;
  History history(model.history_columns(), false, options.output.history_memory);
  if (restart) {
    check_solid_layout(*restart, model.solid_layout());
    model.restore_state(restart->archive);
  }
  const ShotOutcome shot =
      run_shot(options, model, control, out, out.dir / "fields", out.dir / "probes", history, "", 1,
               restart ? &restart->archive : nullptr, nullptr);
  result.completed = shot.completed;
  result.signal = shot.signal;
  result.message = shot.message;
  finish_summary(options, control, model, result, out, shot.steps, model.time_shares(),
                 model.fluid_cell_stages(), model.solid_element_steps(), nullptr);
  return result;
}

} // namespace

RunResult run_model(const io::CaseOptions& options, PhysicsModel& model,
                    const RunControl& control) {
  return run_single(options, model, control, nullptr);
}

RunResult run_case(const io::CaseOptions& options, const RunControl& control) {
  // Issue 19: refuse before any large allocation a case the memory cannot hold.
  if (ranks() > 1) refuse_on_several_ranks(options, ranks());
  const MemoryEstimate need = estimate_memory(options);
  if (!control.force) refuse_if_too_large(need, available_memory());
  RunControl with_estimate = control;
  with_estimate.memory_estimate = need.total();
  with_estimate.memory_with_checkpoint = need.with_checkpoint();
  std::optional<LoadedCheckpoint> restart;
  if (control.restart)
    restart = load_latest_checkpoint(control.out_dir, checkpoint_case_hash(options),
                                     omp_get_max_threads(), ranks(),
                                     par::Communicator::world().rank(), run_decomposition(options));
  const LoadedCheckpoint* from = restart ? &*restart : nullptr;
  if (options.shots.count > 1) return run_shots(options, with_estimate, from);
  std::unique_ptr<PhysicsModel> model;
  try {
    model = make_model(options);
  } catch (const std::bad_alloc&) {
    throw OutOfMemory(fmt::format("out of memory while building the model (fluid arrays, solid "
                                  "mesh); {}",
                                  memory_line(need)));
  }
  return run_single(options, *model, with_estimate, from);
}

} // namespace shockfrac::run
