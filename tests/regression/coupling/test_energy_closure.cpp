// The solid's energy budget in a coupled run that erodes (physics.md 6.2): cases/validation-coarse
// at solid and fluid h = 0.2 mm to 10 us (first erosion near 6.2 us, about 150 elements by the
// end). W_in = E_k + E_s + E_d + E_er + E_q within 1 % of max W_in at every step of the history;
// E_T is the measured W_in, the acoustic estimate stays as E_T_estimate. The fluid's own balance
// (diagnostics/fluid_balance.hpp): its total form (h0 times the mass balance subtracted) closes
// within 3 % of the fluid's energy scale (0.5 % measured; the embedded boundary is not exactly
// conservative), the acoustic form loses energy (the scheme's and the shock's dissipation), mass
// within 1 % of the fluid's.
#include "io/case.hpp"
#include "run/driver.hpp"
#include "support/csv_columns.hpp"
#include "support/eroding_run.hpp"
#include "support/temp_dir.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace shockfrac;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using test::read_csv;

} // namespace

TEST(CoupledEnergy, ErodingRunClosesTheSolidBudgetWithinOnePercent) {
  const fs::path dir = shockfrac::test::scratch_dir("energy_closure");
  const run::RunResult r = test::eroding_coupled_run(dir);
  ASSERT_TRUE(r.completed) << r.message;
  const json& s = r.summary;
  const json& e = s["energy"];
  ASSERT_TRUE(s["fracture"]["occurred"].get<bool>());
  const int eroded = s["fracture"]["eroded"].get<int>();
  EXPECT_GT(eroded, 20);
  // Erosion that does not ring (docs/model.md 5.3): the stress peak after the first erosion stays
  // within twice the peak before it.
  const double before = s["stress"]["sigma_max_before_fracture"]["value"].get<double>();
  EXPECT_GT(before, 16.3e6);
  EXPECT_LE(s["stress"]["sigma_max"]["value"].get<double>(), 2.0 * before);

  // Every history row (every coupled step): the residual against max W_in so far and overall.
  const auto h = read_csv(dir / "history.csv");
  const auto& W = h.at("W_in");
  const double W_max = *std::max_element(W.begin(), W.end());
  double worst = 0.0, worst_t = 0.0;
  for (std::size_t k = 0; k < W.size(); ++k) {
    const double sum =
        h.at("E_k")[k] + h.at("E_s")[k] + h.at("E_d")[k] + h.at("E_er")[k] + h.at("E_q")[k];
    if (std::abs(W[k] - sum) > worst) worst = std::abs(W[k] - sum), worst_t = h.at("t")[k];
  }
  const json& fb = e["fluid_balance"];
  std::printf(
      "[ coupled ] energy, %d eroded: W_in %.4f mJ (max %.4f), E_k %.4f, E_s %.4f, E_d "
      "%.4f, E_er %.4f, E_q %.4f mJ; max |residual| %.2e of max W_in (history, at %.2f us), "
      "%.2e (every solid step); E_T %.4f mJ, estimate %.4f mJ, efficiency %.3f; fluid "
      "balance: total %.3g J, acoustic %.3g J\n",
      eroded, 1e3 * e["W_in"].get<double>(), 1e3 * W_max, 1e3 * e["E_k"].get<double>(),
      1e3 * e["E_s"].get<double>(), 1e3 * e["E_d"].get<double>(), 1e3 * e["E_er"].get<double>(),
      1e3 * e["E_q"].get<double>(), worst / W_max, worst_t * 1e6, e["closure"].get<double>(),
      1e3 * e["E_T"].get<double>(), 1e3 * e["E_T_estimate"].get<double>(),
      e["efficiency"].get<double>(), fb["total"]["residual"].get<double>(),
      fb["acoustic"]["residual"].get<double>());
  EXPECT_LT(worst, 0.01 * W_max);
  EXPECT_LT(e["closure"].get<double>(), 0.01);
  // W_in_max is over every solid sub-step, the history over the coupled steps.
  EXPECT_GE(e["W_in_max"].get<double>(), W_max * (1 - 1e-9));
  EXPECT_LT(e["W_in_max"].get<double>(), W_max * (1 + 1e-3));
  // The terms that erosion brings are present and not small: leaving one out breaks the closure.
  EXPECT_GT(e["E_d"].get<double>(), 0.05 * W_max);
  EXPECT_GT(e["E_er"].get<double>(), 0.02 * W_max);
  EXPECT_EQ(e["E_q"].get<double>(), 0.0); // no bulk viscosity in the case

  // E_T is the measured work; the acoustic estimate E_p 4 Z1 Z2 / (Z1 + Z2)^2 stays as before.
  EXPECT_EQ(e["E_T"].get<double>(), e["W_in"].get<double>());
  EXPECT_NEAR(e["E_T"].get<double>(), W.back(), 1e-8 * W_max);
  const solid::ElasticMaterial m; // the case keeps the default BegoStone
  const double C_L = std::sqrt(m.E * (1 - m.nu) / ((1 + m.nu) * (1 - 2 * m.nu)) / m.rho);
  const double Z1 = 1000 * 1449.06, Z2 = m.rho * C_L;
  const double E_p = e["E_p"].get<double>();
  EXPECT_NEAR(e["E_T_estimate"].get<double>(), E_p * 4 * Z1 * Z2 / ((Z1 + Z2) * (Z1 + Z2)),
              1e-3 * E_p);
  const double scale = fb["scale"].get<double>();
  EXPECT_GE(scale, W_max);
  EXPECT_GT(scale, fb["acoustic"]["initial"].get<double>() * (1 - 1e-12));
  EXPECT_LT(std::abs(fb["total"]["relative"].get<double>()), 0.03);
  EXPECT_LT(fb["acoustic"]["residual"].get<double>(), 0.0);
  EXPECT_GT(fb["acoustic"]["relative"].get<double>(), -0.5);
  EXPECT_LT(std::abs(fb["mass"]["relative"].get<double>()), 0.01);
  EXPECT_GT(e["E_fr"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(e["efficiency"].get<double>(), e["E_fr"].get<double>() / e["E_T"].get<double>());

  // The fluid's balance is reported (not asserted: the embedded boundary is not conservative).
  for (const char* form : {"total", "acoustic"})
    for (const char* k : {"change", "far_field_out", "W_in", "residual", "relative"})
      EXPECT_TRUE(fb.contains(form) && fb[form].contains(k) &&
                  std::isfinite(fb[form][k].get<double>()))
          << form << "." << k;
}
