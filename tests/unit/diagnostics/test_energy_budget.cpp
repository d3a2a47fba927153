// The energy budget against verification.md 3: energy transmission 4 Z1 Z2/(Z1+Z2)^2 = 0.50629
// with the table's speeds, so E_T = 20.25 mJ for E_p = 40 mJ; the paper's experiment: E_T ~ 20.3
// mJ.
#include "diagnostics/energy_budget.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace shockfrac;

TEST(EnergyBudget, TransmissionAndFractureEnergy) {
  waveform::WaveformSpec spec; // the em-lithotripter approximation (physics.md 2.5)
  const waveform::Waveform w = waveform::make_waveform(spec);
  const waveform::Water water;
  const double Z2 = 1995.0 * 4159.0; // rho_s C_L with the measured table's C_L
  const auto b = diagnostics::energy_budget(w, 9.43e-3, waveform::RadialProfile::lithotripter_focal,
                                            water, Z2, 2.0e-5, 21.88);
  EXPECT_NEAR(b.E_p, 40.25e-3, 0.01 * 40.25e-3);
  const double Z1 = water.impedance();
  EXPECT_NEAR(4 * Z1 * Z2 / ((Z1 + Z2) * (Z1 + Z2)), 0.50629, 2e-5);
  EXPECT_NEAR(b.E_T / b.E_p, 0.50629, 2e-5);
  EXPECT_NEAR(b.E_T, 20.38e-3, 0.01 * 20.38e-3); // 0.50629 x 40.25 mJ
  EXPECT_DOUBLE_EQ(b.E_fr, 2.0e-5 * 21.88);
  EXPECT_DOUBLE_EQ(b.efficiency, b.E_fr / b.E_T);
  EXPECT_GT(b.E_p_tensile, 0.0);
  EXPECT_LT(b.E_p_tensile, b.E_p);
}
