# The validation experiment's BegoStone S3 tilted 20 degrees about z (solid.body.rotate, about the
# proximal face's centre) in the half domain z >= 0 (fluid.grid.symmetry: [z]): the axis runs along
# (cos 20, sin 20, 0), the proximal rim reaches x = -1.61 mm and y from -4.43 to 7.97 mm. The
# incident wave stays axisymmetric about x. Coarse as validation-3d.
name: tilted-3d
geometry: 3d
time: {end: 10 us, cfl: 0.5}
fluid:
  grid:
    symmetry: [z]
    min: [-20 mm, -11 mm, 0 mm]
    max: [15 mm, 13 mm, 9 mm]
    h: 0.1 mm
    refine: {min: [-18 mm, -5.2 mm, 0 mm], max: [12.5 mm, 9 mm, 5.2 mm]}
    stretch: 1.1
  scheme: {limiter: mp5}   # as cases/validation.yaml
solid:
  body: {shape: cylinder, length: 10.34 mm, diameter: 9.43 mm, rotate: {axis: [0, 0, 1], angle: 20}}
  h: 0.1 mm
shock:
  waveform: {preset: em-lithotripter}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  dir: out/tilted-3d
  every: 1 us
