# Solid only, runnable axisymmetric or as a 3D quarter slice (--set geometry=3d): a 4 x 4 mm
# BegoStone cylinder under the transmitted SW-A4 pulse on its proximal face, 4 us. Small enough
# for tetrahedra at h = 0.1 mm; compares the axis response of the two geometries.
name: solid_pulse_slice
geometry: axisymmetric
time: {end: 4 us}
solid:
  body: {shape: cylinder, length: 4 mm, diameter: 4 mm}
  h: 0.1 mm
  load:
    type: surface_pressure
    faces: proximal
    waveform: {preset: SW-A4, scale: 1.70}
output:
  dir: out/solid_pulse_slice
  every: 0.1 us
