// The driver with a model of known behaviour: exact output times, complete files, refusal to
// overwrite, and a numerical failure that stops the run while keeping what was written.
#include "core/error.hpp"
#include "io/case.hpp"
#include "run/driver.hpp"
#include "run/output_schedule.hpp"
#include "support/file_text.hpp"
#include "support/temp_dir.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

// x(t) = t^2 integrated exactly by x += 2 t dt + dt^2; fails at t_fail with a NumericalError.
class QuadraticModel : public run::PhysicsModel {
public:
  explicit QuadraticModel(double dt, double t_fail = 1e30) : dt_(dt), t_fail_(t_fail) {}
  double time() const override { return t_; }
  double stable_dt() const override { return dt_; }
  void advance(double dt) override {
    if (t_ + dt > t_fail_)
      throw NumericalError(fmt::format("x went non-finite at t = {} s", t_ + dt));
    x_ += 2 * t_ * dt + dt * dt;
    t_ += dt;
  }
  std::vector<std::string> history_columns() const override { return {"x"}; }
  std::vector<double> history_values() const override { return {x_}; }
  double probe(std::string_view, const std::array<double, 3>& p) const override {
    return x_ + p[0];
  }
  std::vector<run::WrittenField> write_fields(const fs::path& dir, int index) const override {
    std::string name = fmt::format("q_{:04d}.txt", index);
    std::ofstream(dir / name) << t_;
    return {{"quadratic", name}};
  }
  void summarize(nlohmann::json& s) const override { s["x"] = x_; }

private:
  double dt_, t_fail_, t_ = 0, x_ = 0;
};

io::CaseOptions options_for(const fs::path& dir) {
  return io::parse_case(R"(
name: mock
geometry: 1d
time: {end: 1 us}
output:
  every: 0.25 us
  at: [0.3 us]
  probes: [{name: line, from: [0 mm], to: [1 mm], n: 3, fields: [p], at: [0.5 us, 0.7 us]}]
)",
                        "mock.yaml", std::vector<std::string>{"output.dir=" + dir.string()});
}

fs::path fresh_dir(const char* name) {
  fs::path dir = shockfrac::test::scratch_dir(name);
  fs::remove_all(dir);
  return dir;
}

} // namespace

TEST(Driver, WritesEveryOutputAtExactTimes) {
  const fs::path dir = fresh_dir("driver_outputs");
  QuadraticModel model(0.07e-6);
  run::RunControl control;
  control.progress = core::Progress::Mode::quiet;
  control.echo_log = false;
  run::RunResult r = run::run_model(options_for(dir), model, control);
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_NEAR(model.time(), 1e-6, 1e-18);
  // x = t^2 exactly whatever the (shortened) steps were.
  EXPECT_NEAR(r.summary["x"].get<double>(), 1e-12, 1e-24);
  for (const char* f : {"summary.json", "history.csv", "case.resolved.yaml", "log.txt",
                        "probes/line.csv", "fields/quadratic.pvd"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  // Snapshots at 0, 0.25, 0.3, 0.5, 0.75, 1 us: their files hold the exact times.
  const double expected[] = {0, 0.25e-6, 0.3e-6, 0.5e-6, 0.75e-6, 1e-6};
  for (int i = 0; i < 6; ++i) {
    std::ifstream in(dir / "fields" / fmt::format("q_{:04d}.txt", i));
    double t = -1;
    in >> t;
    EXPECT_NEAR(t, expected[i], 1e-18) << "snapshot " << i;
  }
  EXPECT_FALSE(fs::exists(dir / "fields" / "q_0006.txt"));
  auto probe = test::file_lines(dir / "probes/line.csv");
  ASSERT_EQ(probe.size(), 1u + 2 * 3);
  EXPECT_EQ(probe[0], "t,x,y,z,p");
  EXPECT_EQ(probe[1].substr(0, 6), "5e-07,");
  auto history = test::file_lines(dir / "history.csv");
  EXPECT_EQ(history[0], "t,dt,x");
  EXPECT_EQ(history.size(), 2u + static_cast<std::size_t>(r.summary["time"]["steps"].get<long>()));
  EXPECT_EQ(r.summary["status"], "completed");
  EXPECT_TRUE(r.summary["performance"].contains("wall_s"));
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    EXPECT_NE(entry.path().extension(), ".partial") << entry.path();
}

TEST(Driver, RefusesToOverwriteAPreviousRun) {
  const fs::path dir = fresh_dir("driver_overwrite");
  run::RunControl control;
  control.progress = core::Progress::Mode::quiet;
  control.echo_log = false;
  QuadraticModel first(0.1e-6);
  run::run_model(options_for(dir), first, control);
  QuadraticModel second(0.1e-6);
  EXPECT_THROW(run::run_model(options_for(dir), second, control), InputError);
  control.overwrite = true;
  QuadraticModel third(0.1e-6);
  EXPECT_TRUE(run::run_model(options_for(dir), third, control).completed);
}

TEST(Driver, NumericalFailureStopsTheRunAndKeepsOutputs) {
  const fs::path dir = fresh_dir("driver_failure");
  run::RunControl control;
  control.progress = core::Progress::Mode::quiet;
  control.echo_log = false;
  QuadraticModel model(0.1e-6, 0.62e-6);
  run::RunResult r = run::run_model(options_for(dir), model, control);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.message.find("non-finite"), std::string::npos);
  EXPECT_EQ(r.summary["status"], "failed");
  EXPECT_NEAR(r.summary["time"]["reached"].get<double>(), 0.6e-6, 1e-18);
  EXPECT_TRUE(fs::exists(dir / "fields/q_0003.txt")); // 0.5 us: the last good snapshot
  EXPECT_FALSE(fs::exists(dir / "fields/q_0004.txt"));
  EXPECT_EQ(test::file_lines(dir / "probes/line.csv").size(), 1u + 3); // sampled at 0.5 us only
  std::stringstream log;
  log << std::ifstream(dir / "log.txt").rdbuf();
  EXPECT_NE(log.str().find("run stopped"), std::string::npos);
}

TEST(Driver, StepToEventSplitsTheGapIntoEqualSteps) {
  EXPECT_DOUBLE_EQ(run::step_to_event(0.0, 1.0, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(run::step_to_event(0.0, 1.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(run::step_to_event(0.0, 1.0, 8.3), 8.3 / 9);
  EXPECT_DOUBLE_EQ(run::step_to_event(1.0, 0.1, 1.2), 0.2 / 2); // no third sliver step
  EXPECT_DOUBLE_EQ(run::step_to_event(0.0, 1.0, 3.0 * (1 + 1e-15)), 1.0 * (1 + 1e-15));
}

// A step shortened once per output interval pumps the highest mode of the explicit solid
// (variable-step central difference); between two output times the driver takes equal steps.
TEST(Driver, TakesEqualStepsBetweenOutputTimes) {
  class StepRecorder : public QuadraticModel {
  public:
    using QuadraticModel::QuadraticModel;
    void advance(double dt) override {
      steps.push_back({time(), dt});
      QuadraticModel::advance(dt);
    }
    std::vector<std::pair<double, double>> steps;
  };
  const fs::path dir = fresh_dir("driver_equal_steps");
  StepRecorder model(0.07e-6);
  run::RunControl control;
  control.progress = core::Progress::Mode::quiet;
  control.echo_log = false;
  ASSERT_TRUE(run::run_model(options_for(dir), model, control).completed);
  const double events[] = {0, 0.25e-6, 0.3e-6, 0.5e-6, 0.7e-6, 0.75e-6, 1e-6};
  std::size_t k = 0;
  for (int i = 0; i + 1 < 7; ++i) {
    const double gap = events[i + 1] - events[i];
    const double expected = gap / std::ceil(gap / 0.07e-6 * (1 - 1e-12));
    for (; k < model.steps.size() && model.steps[k].first < events[i + 1] - 1e-18; ++k) {
      EXPECT_NEAR(model.steps[k].second, expected, 1e-12 * expected)
          << "step at t = " << model.steps[k].first;
      EXPECT_LE(model.steps[k].second, 0.07e-6 * (1 + 1e-12));
    }
  }
  EXPECT_EQ(k, model.steps.size());
}

// The solid pulse of cases/solid_pulse.yaml on a thin cylinder with a probe every 0.05 us: with
// a shortened step every probe interval the highest mode grew ~1 % per step and sigma_1 reached
// 1e12 Pa by 10 us. Equal steps keep the undamaged elastic response bounded by the load scale.
TEST(Driver, SolidPulseWithFrequentProbesStaysBounded) {
  const fs::path dir = fresh_dir("driver_solid_pulse");
  const auto options =
      io::parse_case(R"(
name: thin_pulse
geometry: axisymmetric
time: {end: 10 us}
solid:
  body: {shape: cylinder, length: 5 mm, diameter: 0.6 mm}
  h: 0.05 mm
  damage: {model: none}
  load: {type: surface_pressure, faces: proximal, waveform: {preset: SW-A4, scale: 1.70}}
output:
  every: 5 us
  probes: [{name: axis, from: [0 mm, 0 mm], to: [5 mm, 0 mm], n: 5, fields: [sigma1], every: 0.05 us}]
)",
                     "thin.yaml", std::vector<std::string>{"output.dir=" + dir.string()});
  run::RunControl control;
  control.progress = core::Progress::Mode::quiet;
  control.echo_log = false;
  const run::RunResult r = run::run_case(options, control);
  ASSERT_TRUE(r.completed) << r.message;
  const double peak = r.summary["stress"]["sigma_max"]["value"].get<double>();
  EXPECT_LT(peak, 60e6); // Pa; load peak 34 MPa
  EXPECT_GT(peak, 10e6);
}
