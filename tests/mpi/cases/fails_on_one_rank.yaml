# Two water states flying apart near x = 3 mm with no cavitation floor: the pressure falls below
# -p_inf within a few steps in the box that holds x0 (tests/mpi: every rank stops, no hang).
name: mpi_fails_on_one_rank
geometry: axisymmetric
time: {end: 2 us, cfl: 0.5}
fluid:
  grid: {min: [-4 mm, 0 mm], max: [4 mm, 2 mm], h: 0.2 mm}
  cavitation: {model: none}
  initial:
    type: riemann
    x0: 3 mm
    left: {u: -3000 m/s}
    right: {u: 3000 m/s}
output:
  every: 1 us
