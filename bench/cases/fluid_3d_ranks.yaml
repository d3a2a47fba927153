# scripts/bench_ranks.sh: the 3D validation slice's fluid alone (h = 0.2 mm, MP5, about 240k
# cells), a few steps of the incident pulse: the fluid stage on ranks x threads.
name: bench_fluid_3d_ranks
geometry: 3d
time: {end: 0.8 us, cfl: 0.5}
fluid:
  grid:
    min: [-20 mm, 0 mm, 0 mm]
    max: [14 mm, 9 mm, 9 mm]
    h: 0.2 mm
    refine: {min: [-18 mm, 0 mm, 0 mm], max: [11 mm, 5.2 mm, 5.2 mm]}
    stretch: 1.1
  scheme: {limiter: mp5}
shock:
  waveform: {preset: em-lithotripter}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  every: 0 s
