# The validation waveform with its tensile phase removed, against the original (physics.md 4).
name: tensile_removed
base: ../validation.yaml
set: {output.every: 0 us}
vary:
  shock.waveform: [{preset: em-lithotripter}, {preset: em-lithotripter, truncate_tensile: true}]
plot: {x: energy.E_p_tensile, y: [damage.D_avg, stress.sigma_max.value]}
