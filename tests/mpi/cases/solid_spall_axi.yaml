# Solid only, axisymmetric (tests/mpi: the same solid on 1 to 4 ranks): a 4 x 4 mm cylinder under
# three times the transmitted SW-A4 pulse on its proximal face; the reflected tension erodes
# elements near the distal face (nonlocal damage, the dangling rule, release over time).
name: mpi_solid_spall_axi
geometry: axisymmetric
time: {end: 4 us}
solid:
  body: {shape: cylinder, length: 4 mm, diameter: 4 mm}
  h: 0.1 mm
  load:
    type: surface_pressure
    faces: proximal
    waveform: {preset: SW-A4, scale: 5.0}
output:
  every: 1 us
  probes:
    - {name: axis, from: [0 mm, 0 mm], to: [4 mm, 0 mm], n: 41, fields: [sigma1, D, ux], every: 0.25 us}
