# Solid only, the 3D quarter slice of a 4 x 4 mm cylinder in coarse tetrahedra under the
# transmitted SW-A4 pulse (tests/mpi: the same solid on 1 to 4 ranks; nonlocal damage mirrored
# across the symmetry planes).
name: mpi_solid_pulse_3d
geometry: 3d
time: {end: 2 us}
solid:
  body: {shape: cylinder, length: 4 mm, diameter: 4 mm}
  h: 0.4 mm
  damage: {regularization: {length: 0.6 mm}}
  load:
    type: surface_pressure
    faces: proximal
    waveform: {preset: SW-A4, scale: 5.0}
output:
  every: 1 us
  probes:
    - {name: axis, from: [0 mm, 0 mm, 0 mm], to: [4 mm, 0 mm, 0 mm], n: 21, fields: [sigma1, ux], every: 0.25 us}
