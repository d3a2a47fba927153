# A coarse fluid-only pulse in a 3D 90-degree slice (tests/mpi: the same fields on 1 to 4 ranks).
name: mpi_pulse_3d
geometry: 3d
time: {end: 1 us, cfl: 0.5}
fluid:
  grid:
    min: [-6 mm, 0 mm, 0 mm]
    max: [4 mm, 3 mm, 3 mm]
    h: 0.25 mm
    refine: {min: [-5 mm, 0 mm, 0 mm], max: [3 mm, 2 mm, 2 mm]}
    stretch: 1.15
  scheme: {limiter: mp5}
shock:
  waveform: {preset: SW-A4}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  every: 0.5 us
  probes:
    - {name: axis, from: [-5 mm, 0 mm, 0 mm], to: [3 mm, 0 mm, 0 mm], n: 33, fields: [rho, u, p], every: 0.25 us}
    - {name: off_axis, from: [-2 mm, 1 mm, 0.7 mm], fields: [p, v, w], every: 0.05 us}
