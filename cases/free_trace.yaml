# A measured (here synthetic) hydrophone trace as the incident wave in free water: the file's
# header names its units (time_us,pressure_MPa) and `onset: auto` trims its 1 us pre-trigger
# baseline (docs/case-reference.md, Trace files). A fluid-only case.
name: free_trace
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
  waveform: {trace: traces/hydrophone_example.csv, onset: auto}
  front: -3 mm
  radial_profile: lithotripter_focal
output:
  dir: out/free_trace
  every: 1 us
  probes:
    - {name: sensor, from: [5 mm, 0 mm], fields: [p], every: 0.01 us}
