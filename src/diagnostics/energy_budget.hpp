// The energy budget of physics.md 5 (Griffith estimate): incident acoustic energy E_p (Eq. 20),
// transmitted E_T = E_p [1 - ((Z1 - Z2)/(Z1 + Z2))^2], fracture energy E_fr = A_fr gamma_s and
// the efficiency E_fr / E_T.
#pragma once

#include "waveform/acoustic_energy.hpp"
#include "waveform/waveform.hpp"

namespace shockfrac::diagnostics {

struct EnergyBudget {
  double E_p = 0;         // J, incident, over the body's cross-section
  double E_p_tensile = 0; // J, the tensile phase alone
  double E_T = 0;         // J, transmitted (normal-incidence acoustic estimate)
  double E_fr = 0;        // J
  double efficiency = 0;  // E_fr / E_T
};

/// `diameter` of the body's cross-section (m), solid impedance Z2 = rho_s C_L (kg/(m2 s)),
/// fracture area (m2, full body), surface energy gamma_s (J/m2).
EnergyBudget energy_budget(const waveform::Waveform& incident, double diameter,
                           waveform::RadialProfile profile, const waveform::Water& water, double Z2,
                           double fracture_area, double surface_energy);

/// The same over a given weighted area (m^2, integral of g^2 dA over the body's shadow).
EnergyBudget energy_budget_over(const waveform::Waveform& incident, double weighted_area,
                                const waveform::Water& water, double Z2, double fracture_area,
                                double surface_energy);

} // namespace shockfrac::diagnostics
