// Regression values (issue 20): the summary scalars of the eroding coarse validation run
// (tests/support/eroding_run.hpp) against tests/data/regression_reference.json, each within the
// tolerance the file states. scripts/regenerate_regression_reference.py writes the file; its
// tolerances (1 % first fracture time, one element of position, 5 % + 2 eroded elements, 3 %
// D_avg, 2 % sigma_max, 0.5 % E_T) sit 2 to 13 times above what a 2 % smaller fluid step moves
// (the file's cfl_0.49 values) and below a drift of the physics. A change that moves a value must
// regenerate the file on purpose, its --note and commit message saying why.
#include "support/eroding_run.hpp"
#include "support/temp_dir.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>

using namespace shockfrac;
using nlohmann::json;

namespace {

double summary_value(const json& s, const std::string& key) {
  if (key == "fracture.first_position.x") return s["fracture"]["first_position"][0].get<double>();
  if (key == "fracture.first_position.r") return s["fracture"]["first_position"][1].get<double>();
  const json* node = &s;
  for (std::size_t from = 0; from <= key.size();) {
    const std::size_t dot = std::min(key.find('.', from), key.size());
    node = &(*node)[key.substr(from, dot - from)];
    from = dot + 1;
  }
  return node->get<double>();
}

} // namespace

TEST(RegressionValues, ErodingCoarseRunMatchesTheReference) {
  const json ref = json::parse(std::ifstream(SHOCKFRAC_TEST_DATA "/regression_reference.json"));
  ASSERT_EQ(ref["overrides"].get<std::vector<std::string>>(), test::eroding_run_overrides())
      << "the reference was made from another run: regenerate it";
  const run::RunResult r = test::eroding_coupled_run(test::scratch_dir("regression_values"));
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_TRUE(r.summary["fracture"]["occurred"].get<bool>());
  ASSERT_GE(ref["values"].size(), 8u);
  for (const auto& [key, v] : ref["values"].items()) {
    const double expected = v["value"].get<double>();
    const double allowed = v["abs"].get<double>() + v["rel"].get<double>() * std::abs(expected);
    const double got = summary_value(r.summary, key);
    std::printf("[ regression ] %-26s %.7g (reference %.7g, %+.3g; allowed %.3g)\n", key.c_str(),
                got, expected, got - expected, allowed);
    EXPECT_NEAR(got, expected, allowed) << key;
  }
}
