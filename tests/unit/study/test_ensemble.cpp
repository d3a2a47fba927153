// Ensemble statistics of a study over specimen seeds (physics.md 6.5): mean and sample standard
// deviation per group of the other varied keys, failed runs left out, booleans as fractions.
#include "study/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace shockfrac::study;

namespace {

RunOutcome run(std::string pressure, std::string seed, double location, bool fractured,
               RunStatus status = RunStatus::completed) {
  RunOutcome r;
  r.point.values = {{"shock.p_max", pressure}, {"solid.damage.sigma_star.seed", seed}};
  r.status = status;
  if (status != RunStatus::failed)
    r.summary = {{"fracture", {{"location_x", location}, {"occurred", fractured}}}};
  return r;
}

std::size_t column(const std::string& name) {
  const auto& c = summary_columns();
  return static_cast<std::size_t>(std::find(c.begin(), c.end(), name) - c.begin());
}

} // namespace

TEST(StudyEnsemble, MeanAndStdOverSeedsPerGroup) {
  StudyOptions o;
  o.vary = {{"shock.p_max", {"30 MPa", "40 MPa"}},
            {"solid.damage.sigma_star.seed", {"1", "2", "3"}}};
  StudyReport report;
  report.runs = {run("30 MPa", "1", 7e-3, true),
                 run("30 MPa", "2", 8e-3, true),
                 run("30 MPa", "3", 9e-3, false),
                 run("40 MPa", "1", 6e-3, true),
                 run("40 MPa", "2", 0, true, RunStatus::failed),
                 run("40 MPa", "3", 5e-3, true)};
  const auto rows = ensemble_rows(o, report);
  ASSERT_EQ(rows.size(), 4u);
  const std::size_t x = column("fracture.location_x"), occurred = column("fracture.occurred");
  ASSERT_LT(x, summary_columns().size());
  ASSERT_LT(occurred, summary_columns().size());
  EXPECT_EQ(rows[0].statistic, "mean");
  EXPECT_EQ(rows[0].values, (std::vector<std::string>{"30 MPa", ""}));
  EXPECT_EQ(rows[0].members, 3);
  EXPECT_NEAR(*rows[0].column[x], 8e-3, 1e-15);
  EXPECT_NEAR(*rows[1].column[x], 1e-3, 1e-15); // sample std of 7, 8, 9
  EXPECT_NEAR(*rows[0].column[occurred], 2.0 / 3.0, 1e-15);
  EXPECT_EQ(rows[2].members, 2); // the failed run is left out
  EXPECT_NEAR(*rows[2].column[x], 5.5e-3, 1e-15);
  EXPECT_NEAR(*rows[3].column[x], std::sqrt(0.5) * 1e-3, 1e-15);
  ASSERT_LT(column("damage.D_avg"), summary_columns().size());
  EXPECT_FALSE(rows[0].column[column("damage.D_avg")].has_value()); // absent: empty
}

TEST(StudyEnsemble, NoSeedNoRows) {
  StudyOptions o;
  o.vary = {{"shock.p_max", {"30 MPa"}}};
  StudyReport report;
  report.runs = {run("30 MPa", "1", 7e-3, true)};
  EXPECT_TRUE(ensemble_rows(o, report).empty());
  EXPECT_TRUE(is_seed_key("solid.damage.sigma_star.seed"));
  EXPECT_FALSE(is_seed_key("solid.damage.sigma_star.median"));
}
