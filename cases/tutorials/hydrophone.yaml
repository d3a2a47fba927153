# docs/tutorials/03-hydrophone-trace.md: a measured hydrophone trace (CSV of time,pressure with the
# units in its header) as the incident wave on the BegoStone S3 cylinder. `onset: auto` trims the
# pre-trigger baseline; the trace is copied into the run folder's inputs/.
name: tutorial-hydrophone
geometry: axisymmetric
time: {end: 10 us, cfl: 0.5}
fluid:
  grid:
    min: [-20 mm, 0 mm]
    max: [14 mm, 10 mm]
    h: 0.05 mm
    refine: {min: [-18 mm, 0 mm], max: [11 mm, 5.5 mm]}
    stretch: 1.1
  scheme: {limiter: mp5}
solid:
  body: {shape: cylinder, length: 10.34 mm, diameter: 9.43 mm}
  h: 0.1 mm
shock:
  waveform: {trace: ../traces/hydrophone_example.csv, onset: auto}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  dir: out/tutorials/hydrophone
  every: 1 us
  probes:
    - {name: sensor, from: [-1 mm, 0 mm], fields: [p], every: 0.01 us}
    - {name: axis, from: [0 mm, 0 mm], to: [10.34 mm, 0 mm], n: 105, fields: [sigma1, D], every: 1 us}
