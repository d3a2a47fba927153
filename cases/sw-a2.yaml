# SW-A2 (20 MPa, physics.md 2.4) on specimen S3, planar incident wave (no radial decay).
name: sw-a2
geometry: axisymmetric
solid:
  body: {length: 10.34 mm, diameter: 9.43 mm}
  h: 0.03 mm
shock:
  waveform: {preset: SW-A2}
  radial_profile: none
output:
  dir: out/sw-a2
  every: 1 us
  probes:
    - {name: L3, from: [0 mm, 0 mm], to: [10.34 mm, 0 mm], n: 346, fields: [sigma1, D], every: 0.05 us}
