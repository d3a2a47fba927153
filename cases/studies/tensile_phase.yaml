# Tensile phase study (physics.md 2.4): SW-A1..A5 (20 MPa, same E_p) on S3 without radial decay:
# damage and peak tensile stress against the acoustic energy of the tensile phase.
name: tensile_phase
base: ../validation.yaml
set: {shock.radial_profile: none, output.every: 0 us}
vary:
  shock.waveform: [{preset: SW-A1}, {preset: SW-A2}, {preset: SW-A3}, {preset: SW-A4}, {preset: SW-A5}]
plot: {x: energy.E_p_tensile, y: [damage.D_avg, stress.sigma_max.value]}
