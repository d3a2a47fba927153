# docs/tutorials/01-validation.md: the validation experiment (cases/validation.yaml: BegoStone S3
# in the focus of an electromagnetic lithotripter, nonlocal Tuler-Butcher damage) at half its
# solid resolution (0.06 mm), with the axis and mid-radius probes every microsecond: about a
# minute on two cores. cases/validation.yaml is the published resolution.
name: tutorial-validation
geometry: axisymmetric
time: {end: 10 us, cfl: 0.5}
fluid:
  grid:
    min: [-20 mm, 0 mm]
    max: [16 mm, 12 mm]
    h: 0.05 mm
    refine: {min: [-18 mm, 0 mm], max: [11.5 mm, 5.5 mm]}
    stretch: 1.08
  scheme: {flux: hllc, limiter: mp5, integrator: rk4}
solid:
  body: {shape: cylinder, length: 10.34 mm, diameter: 9.43 mm}
  h: 0.06 mm
  material: {E: 27.4 GPa, nu: 0.27, rho: 1995 kg/m3}
  damage:
    model: tuler_butcher
    sigma_star: 16.3 MPa
    s: 3.5
    alpha: 4.05e-6
    D_c: 0.5
    regularization: {type: nonlocal, length: 0.1 mm}
shock:
  waveform: {preset: em-lithotripter}
  front: -3 mm
  radial_profile: lithotripter_focal
  incident_velocity: simple_wave
output:
  dir: out/tutorials/validation
  every: 1 us
  probes:
    - {name: axis, from: [0 mm, 0 mm], to: [10.34 mm, 0 mm], n: 105, fields: [sigma1, D], every: 1 us}
    - {name: mid_radius, from: [0 mm, 2.35 mm], to: [10.34 mm, 2.35 mm], n: 105, fields: [sigma1, D], every: 1 us}
