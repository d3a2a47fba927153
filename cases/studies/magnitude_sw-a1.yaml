# Magnitude study (physics.md 2.4): SW-A1 scaled by 1.5, 1.25, 1, 0.75, 0.5 (30 to 10 MPa) on S3:
# D_avg against p_max.
name: magnitude_sw-a1
base: ../validation.yaml
set: {shock.radial_profile: none, output.every: 0 us}
vary:
  shock.waveform: [{preset: SW-A1, scale: 1.5}, {preset: SW-A1, scale: 1.25}, {preset: SW-A1}, {preset: SW-A1, scale: 0.75}, {preset: SW-A1, scale: 0.5}]
plot: {x: shock.p_max, y: [damage.D_avg, stress.sigma_max.value]}
