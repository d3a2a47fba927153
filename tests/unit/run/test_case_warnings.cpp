// case_warnings: the shipped validation case is sound; each likely mistake is named with its key.
#include "core/error.hpp"
#include "io/case.hpp"
#include "run/case_warnings.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> warnings_of(const char* case_file, std::vector<std::string> set = {}) {
  return run::case_warnings(io::load_case(fs::path(SHOCKFRAC_SOURCE_DIR) / case_file, set));
}

bool has(const std::vector<std::string>& w, const std::string& text) {
  for (const auto& s : w)
    if (s.find(text) != std::string::npos) return true;
  return false;
}

} // namespace

TEST(CaseWarnings, TheValidationCaseIsSound) {
  EXPECT_TRUE(warnings_of("cases/validation.yaml").empty());
}

TEST(CaseWarnings, EachLikelyMistakeNamesItsKey) {
  // A 40 mm body in a 29.5 mm refined box.
  EXPECT_TRUE(has(warnings_of("cases/validation.yaml", {"solid.body.length=40 mm"}),
                  "not inside the refined box (fluid.grid.refine.min/max)"));
  // A front so far back that the 14.5 mm pulse starts behind the refined box.
  EXPECT_TRUE(
      has(warnings_of("cases/validation.yaml", {"shock.front=-6 mm"}), "fluid.grid.refine.min"));
  // h = 0.1 mm: c0 t_r = 0.136 mm is 1.4 cells.
  EXPECT_TRUE(has(warnings_of("cases/validation-coarse.yaml"), "fluid.grid.h = 0.1 mm resolves"));
  // The outflow far field 5.7 mm behind the body returns waves at 9.9 us, before 10 us.
  EXPECT_TRUE(has(warnings_of("cases/validation.yaml", {"fluid.boundary.far_field=outflow"}),
                  "fluid.grid.max"));
}

namespace {

std::vector<std::string> errors_of(const char* case_file, std::vector<std::string> set = {}) {
  return run::case_errors(io::load_case(fs::path(SHOCKFRAC_SOURCE_DIR) / case_file, set));
}

} // namespace

TEST(CaseErrors, ShippedCasesCanRun) {
  for (const char* c : {"cases/validation.yaml", "cases/validation-coarse.yaml",
                        "cases/validation-3d.yaml", "cases/free_pulse.yaml", "cases/sw-a1.yaml"})
    EXPECT_TRUE(errors_of(c).empty()) << c;
}

TEST(CaseErrors, ABodyOutsideTheGridAndAFrontInsideTheBodyAreRefused) {
  // The cases: a 40 mm body in the validation grid (x up to 16 mm), a front inside it.
  EXPECT_TRUE(has(errors_of("cases/validation.yaml", {"solid.body.length=40 mm"}),
                  "does not fit in the fluid grid (fluid.grid.min/max"));
  EXPECT_TRUE(has(errors_of("cases/validation.yaml", {"solid.body.diameter=30 mm"}),
                  "does not fit in the fluid grid"));
  EXPECT_TRUE(has(errors_of("cases/validation.yaml", {"shock.front=2 mm"}),
                  "shock.front = 2 mm lies inside or past the body"));
  EXPECT_TRUE(has(errors_of("cases/validation.yaml", {"shock.front=-30 mm"}),
                  "shock.front = -30 mm is outside the fluid grid"));
  try {
    run::refuse_impossible_case(
        io::load_case(fs::path(SHOCKFRAC_SOURCE_DIR) / "cases/validation.yaml",
                      std::vector<std::string>{"shock.front=2 mm"}));
    ADD_FAILURE() << "not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot run"), std::string::npos) << e.what();
  }
}

TEST(CaseWarnings, MagnitudesFarFromLithotripsyAreNamed) {
  EXPECT_TRUE(
      has(warnings_of("cases/validation.yaml", {"shock.waveform={preset: SW-A1, scale: 100}"}),
          "far outside the range of lithotripter pulses"));
  EXPECT_TRUE(has(warnings_of("cases/validation-coarse.yaml",
                              {"solid.body.length=0.1 mm", "solid.body.diameter=0.1 mm"}),
                  "far outside the size of kidney stones"));
}
