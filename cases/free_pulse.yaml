# The SW-A4 pulse (20 MPa) in free water, axisymmetric, with the lithotripter's radial decay:
# a fluid-only case (no solid block).
name: free_pulse
geometry: axisymmetric
time: {end: 6 us, cfl: 0.5}
fluid:
  grid:
    min: [-20 mm, 0 mm]
    max: [12 mm, 10 mm]
    h: 0.05 mm
    refine: {min: [-18 mm, 0 mm], max: [10 mm, 5 mm]}
    stretch: 1.08
shock:
  waveform: {preset: SW-A4}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  dir: out/free_pulse
  every: 1 us
  probes:
    - {name: axis, from: [-18 mm, 0 mm], to: [10 mm, 0 mm], n: 561, fields: [rho, u, p], every: 0.5 us}
    - {name: sensor, from: [5 mm, 0 mm], fields: [p], every: 0.01 us}
