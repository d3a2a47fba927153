// The study and calibration plots are readable (issue 21): study.csv's SI columns are drawn in
// mm, us, MPa and mJ with the unit on the axis, varied values keep their unit, and the
// calibration map marks the target location and shot count. The scripts' own functions are
// asserted from python (scripts/plot_study.py, scripts/plot_calibration.py).
#include "study/process_pool.hpp"
#include "support/temp_dir.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

// Runs python3 with `code` (the scripts folder on its path); its output on failure.
void expect_python(const std::string& name, const std::string& code) {
  const fs::path dir = test::scratch_dir("plot_units");
  fs::create_directories(dir);
  study::Command c;
  c.argv = {"/usr/bin/python3", "-c",
            "import sys; sys.path.insert(0, '" + std::string(SHOCKFRAC_SOURCE_DIR) +
                "/scripts')\n" + code};
  c.log = dir / (name + ".log");
  const int code_exit = study::run_command(c);
  std::stringstream log;
  log << std::ifstream(c.log).rdbuf();
  EXPECT_EQ(code_exit, 0) << log.str();
}

} // namespace

TEST(PlotUnits, StudyColumnsAreDrawnInReadableUnits) {
  expect_python("study", R"py(
import plot_study as p
rows = [{"status": "completed", "shock.p_max": "2.5e+07", "energy.E_p": "0.04",
         "fracture.location_x": "0.0076", "stress.sigma_max.time": "3e-06",
         "fluid.grid.h": "0.05 mm", "solid.h": "50 um", "damage.D_avg": "0.1"}]
def check(key, value, label):
    values, got = p.column(rows, key)
    assert abs(values[0] - value) < 1e-9 * max(1, abs(value)), (key, values)
    assert got == label, (key, got)
check("shock.p_max", 25.0, "shock.p_max (MPa)")
check("energy.E_p", 40.0, "energy.E_p (mJ)")
check("fracture.location_x", 7.6, "fracture location x (mm)")
check("stress.sigma_max.time", 3.0, "stress.sigma_max.time (us)")
check("fluid.grid.h", 0.05, "fluid.grid.h (mm)")
check("solid.h", 0.05, "solid.h (mm)")
check("damage.D_avg", 0.1, "damage.D_avg")
)py");
}

TEST(PlotUnits, TheCalibrationMapMarksBothTargets) {
  const fs::path csv = test::scratch_dir("plot_units") / "calibration.csv";
  fs::create_directories(csv.parent_path());
  std::ofstream(csv) << "stage,s,alpha,length,first_shot,location_x,residual_x,residual_shots,"
                        "objective\n"
                        "scan,3,2e-06,0,,,,,\n"
                        "scan,3,8e-06,0,1,0.0081,0.0005,-4,\n"
                        "scan,4,2e-06,0,6,0.0072,-0.0004,1,2.38\n"
                        "scan,4,8e-06,0,5,0.0077,0.0001,0,0.0865\n";
  expect_python("calibration", R"py(
import csv
import plot_calibration as p
a = p.arguments([")py" + csv.string() +
                                   R"py(", "--target", "7.6e-3", "--shots", "5", "--best", "4",
                 "8e-6", "--out", "unused.png"])
fig = p.draw(list(csv.DictReader(open(a.csv))), a)
panels = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
bars = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
assert [ax.get_xlabel() for ax in panels] == ["s", "s"]
assert all("alpha" in ax.get_ylabel() and "Pa" in ax.get_ylabel() for ax in panels)
assert "target 5" in panels[0].get_title() and "target 7.60 mm" in panels[1].get_title()
assert bars[0].get_ylabel() == "shots to first fracture"
assert bars[1].get_ylabel() == "predicted fracture location x (mm)"
def red_line_at(ax, y):
    return any(l.get_color() == "red" and list(l.get_ydata()) == [y, y] for l in ax.get_lines())
assert red_line_at(bars[0], 5), "the target shot count is not marked"
assert any(abs(l.get_ydata()[0] - 7.6) < 1e-9 for l in bars[1].get_lines()), "no target line"
legend = [t.get_text() for t in panels[1].get_legend().get_texts()]
assert "x = target 7.60 mm" in legend and "best" in legend, legend
assert "fractures in shot 5 (target)" in [t.get_text() for t in panels[0].get_legend().get_texts()]
)py");
}
