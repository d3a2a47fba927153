# Solid only: the S3 cylinder loaded on its proximal face by the transmitted
# SW-A4 pulse (1.70 x 20 MPa: what water transmits at normal incidence, verification.md 3),
# axisymmetric, 10 us.
name: solid_pulse
geometry: axisymmetric
time: {end: 10 us}
solid:
  body: {shape: cylinder, length: 10.34 mm, diameter: 9.43 mm}
  h: 0.05 mm
  load:
    type: surface_pressure
    faces: proximal
    waveform: {preset: SW-A4, scale: 1.70}
output:
  dir: out/solid_pulse
  every: 0.5 us
  probes:
    - {name: L3, from: [0 mm, 0 mm], to: [10.34 mm, 0 mm], n: 208, fields: [sigma1, D], every: 0.05 us}
