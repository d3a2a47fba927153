# A coarse fluid-only pulse, axisymmetric (tests/mpi: the same fields on 1 to 4 ranks).
name: mpi_pulse_axi
geometry: axisymmetric
time: {end: 2 us, cfl: 0.5}
fluid:
  grid:
    min: [-8 mm, 0 mm]
    max: [6 mm, 5 mm]
    h: 0.2 mm
    refine: {min: [-6 mm, 0 mm], max: [4 mm, 3 mm]}
    stretch: 1.1
  scheme: {limiter: mp5}
shock:
  waveform: {preset: SW-A4}
  front: -4 mm
  radial_profile: lithotripter_focal
output:
  every: 1 us
  probes:
    - {name: axis, from: [-6 mm, 0 mm], to: [4 mm, 0 mm], n: 41, fields: [rho, u, p], every: 0.5 us}
    - {name: sensor, from: [-1 mm, 1 mm], fields: [p, v], every: 0.05 us}
