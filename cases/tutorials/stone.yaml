# docs/tutorials/02-stone-from-gmsh.md: an irregular stone drawn in Gmsh (stone.geo, meshed by
# shockfrac at solid.h) in the focus of the electromagnetic lithotripter, axisymmetric, 8 us.
name: tutorial-stone
geometry: axisymmetric
time: {end: 8 us, cfl: 0.5}
fluid:
  grid:
    min: [-20 mm, 0 mm]
    max: [14 mm, 10 mm]
    h: 0.05 mm
    refine: {min: [-18 mm, 0 mm], max: [9.5 mm, 4.5 mm]}
    stretch: 1.1
  scheme: {limiter: mp5}
solid:
  body: {shape: gmsh, file: stone.geo}
  h: 0.05 mm
shock:
  waveform: {preset: em-lithotripter}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  dir: out/tutorials/stone
  every: 1 us
  probes:
    - {name: axis, from: [0 mm, 0 mm], to: [8 mm, 0 mm], n: 81, fields: [sigma1, D], every: 1 us}
