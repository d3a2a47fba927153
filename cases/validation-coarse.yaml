# A coarse version of cases/validation.yaml for the demo and CI smoke runs (minutes, not hours):
# solid h = 0.1 mm, fluid h = 0.1 mm near the body.
name: validation-coarse
geometry: axisymmetric
time: {end: 10 us, cfl: 0.5}
fluid:
  grid:
    min: [-20 mm, 0 mm]
    max: [14 mm, 10 mm]
    h: 0.1 mm
    refine: {min: [-18 mm, 0 mm], max: [11 mm, 5.5 mm]}
    stretch: 1.1
  scheme: {limiter: mp5}   # as cases/validation.yaml
solid:
  body: {shape: cylinder, length: 10.34 mm, diameter: 9.43 mm}
  h: 0.1 mm
shock:
  waveform: {preset: em-lithotripter}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  dir: out/validation-coarse
  every: 1 us
  at: [4.21 us, 6.45 us, 7.25 us]
  probes:
    - {name: L3, from: [0 mm, 0 mm], to: [10.34 mm, 0 mm], n: 104, fields: [sigma1, D], every: 0.1 us}
