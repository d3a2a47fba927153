# The validation experiment's BegoStone S3 with its axis 2 mm off the focal axis in y (issue 18):
# the half domain z >= 0 (fluid.grid.symmetry: [z]), the stone's axis at y = 2 mm, z = 0; the
# incident wave stays axisymmetric about the focal axis y = z = 0. Coarse as validation-3d.
name: offaxis-3d
geometry: 3d
time: {end: 10 us, cfl: 0.5}
fluid:
  grid:
    symmetry: [z]
    min: [-20 mm, -12 mm, 0 mm]
    max: [14 mm, 14 mm, 9 mm]
    h: 0.1 mm
    refine: {min: [-18 mm, -3.2 mm, 0 mm], max: [11 mm, 7.2 mm, 5.2 mm]}
    stretch: 1.1
  scheme: {limiter: mp5}   # as cases/validation.yaml
solid:
  body: {shape: cylinder, length: 10.34 mm, diameter: 9.43 mm, offset: [0 mm, 2 mm, 0 mm]}
  h: 0.1 mm
shock:
  waveform: {preset: em-lithotripter}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  dir: out/offaxis-3d
  every: 1 us
  probes:
    - {name: axis, from: [0 mm, 2 mm, 0 mm], to: [10.34 mm, 2 mm, 0 mm], n: 104, fields: [sigma1, D], every: 0.1 us}
