// energy_budget: physics.md 5.
#include "diagnostics/energy_budget.hpp"

namespace shockfrac::diagnostics {

EnergyBudget energy_budget(const waveform::Waveform& incident, double diameter,
                           waveform::RadialProfile profile, const waveform::Water& water, double Z2,
                           double fracture_area, double surface_energy) {
  return energy_budget_over(incident, waveform::weighted_area(diameter, profile), water, Z2,
                            fracture_area, surface_energy);
}

EnergyBudget energy_budget_over(const waveform::Waveform& incident, double weighted_area,
                                const waveform::Water& water, double Z2, double fracture_area,
                                double surface_energy) {
  const double Z1 = water.impedance();
  const double R = (Z1 - Z2) / (Z1 + Z2);
  EnergyBudget b;
  b.E_p = weighted_area * waveform::pressure_squared_integral(incident) / Z1; // Eq. 20
  b.E_p_tensile =
      weighted_area * waveform::pressure_squared_integral(incident, waveform::Phase::tensile) / Z1;
  b.E_T = b.E_p * (1 - R * R);
  b.E_fr = fracture_area * surface_energy;
  b.efficiency = b.E_T > 0 ? b.E_fr / b.E_T : 0;
  return b;
}

} // namespace shockfrac::diagnostics
