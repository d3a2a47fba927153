# An irregular stone from a Gmsh .geo (cases/stones/irregular.geo: an ellipsoid with a lobe off
# its axis, about 7.7 x 6.5 x 5.5 mm) in the full 3D domain (fluid.grid.symmetry: []), under the
# validation case's lithotripter pulse. E_p is over the stone's own shadow. Coarse: h = 0.2 mm.
name: irregular-3d
geometry: 3d
time: {end: 10 us, cfl: 0.5}
fluid:
  grid:
    symmetry: []
    min: [-20 mm, -9 mm, -9 mm]
    max: [12 mm, 9 mm, 9 mm]
    h: 0.2 mm
    refine: {min: [-18 mm, -4.5 mm, -4.5 mm], max: [9 mm, 4.5 mm, 4.5 mm]}
    stretch: 1.1
  scheme: {limiter: mp5}
solid:
  body: {shape: gmsh, file: stones/irregular.geo}
  h: 0.2 mm
shock:
  waveform: {preset: em-lithotripter}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  dir: out/irregular-3d
  every: 1 us
