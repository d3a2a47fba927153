// energy_budget: physics.md 5.
#include "diagnostics/energy_budget.hpp"

namespace shockfrac::diagnostics {

EnergyBudget energy_budget(const waveform::Waveform& incident, double diameter,
                           waveform::RadialProfile profile, const waveform::Water& water, double Z2,
                           double fracture_area, double surface_energy) {
  const waveform::AcousticEnergy e = waveform::acoustic_energy(incident, diameter, profile, water);
  const double Z1 = water.impedance();
  const double R = (Z1 - Z2) / (Z1 + Z2);
  EnergyBudget b;
  b.E_p = e.E_p;
  b.E_p_tensile = e.E_p_tensile;
  b.E_T = e.E_p * (1 - R * R);
  b.E_fr = fracture_area * surface_energy;
  b.efficiency = b.E_T > 0 ? b.E_fr / b.E_T : 0;
  return b;
}

} // namespace shockfrac::diagnostics
