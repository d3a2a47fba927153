# The base case of docs/tutorials/04-study.md (study.yaml varies the peak pressure): the S3
# cylinder on coarse meshes (solid and fluid h = 0.1 mm), 10 us, no snapshots.
name: tutorial-study-base
geometry: axisymmetric
time: {end: 10 us, cfl: 0.5}
fluid:
  grid:
    min: [-20 mm, 0 mm]
    max: [14 mm, 10 mm]
    h: 0.1 mm
    refine: {min: [-18 mm, 0 mm], max: [11 mm, 5.5 mm]}
    stretch: 1.1
  scheme: {limiter: mp5}
solid:
  body: {shape: cylinder, length: 10.34 mm, diameter: 9.43 mm}
  h: 0.1 mm
shock:
  waveform: {preset: em-lithotripter}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  dir: out/tutorials/study_base
  every: 0 us
