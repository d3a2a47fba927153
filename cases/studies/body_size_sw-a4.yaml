# Body size study (physics.md 2.1): specimens S1..S6 (same L/d) hit by SW-A4 without radial decay:
# D_avg against L / L_SW (L_SW = c0 T = 14.49 mm).
name: body_size_sw-a4
base: ../validation.yaml
set: {shock.waveform: {preset: SW-A4}, shock.radial_profile: none, output.every: 0 us}
zip: true
vary:
  solid.body.length: [15.51 mm, 12.93 mm, 10.34 mm, 7.76 mm, 5.17 mm, 2.59 mm]
  solid.body.diameter: [14.15 mm, 11.79 mm, 9.43 mm, 7.07 mm, 4.72 mm, 2.36 mm]
  fluid.grid.refine.max: [[16.5 mm, 8 mm], [14 mm, 6.5 mm], [11.5 mm, 5.5 mm], [9 mm, 4.5 mm], [6.5 mm, 3 mm], [4 mm, 2 mm]]
  fluid.grid.max: [[21 mm, 16 mm], [18 mm, 14 mm], [16 mm, 12 mm], [14 mm, 12 mm], [12 mm, 12 mm], [10 mm, 12 mm]]
plot: {x: solid.body.length, y: [damage.D_avg, stress.sigma_max.value]}
