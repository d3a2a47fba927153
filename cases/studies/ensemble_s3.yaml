# Statistical specimens (physics.md 6.5): eight BegoStone S3 specimens of the validation case,
# each a Weibull sigma_star field (median 16.3 MPa, modulus 10, correlated over 0.3 mm; both
# assumed: no measured modulus for BegoStone), hit by up to five identical shots, stopping at the
# first fracture. study.csv ends with the ensemble's mean and standard deviation rows: compare
# the location with the experiment's 7.6 +- 0.34 mm over 8 specimens.
name: ensemble_s3
base: ../validation.yaml
set:
  shots: {count: 5, stop_at_fracture: true}
  solid.damage.sigma_star: {distribution: weibull, median: 16.3 MPa, modulus: 10, correlation_length: 0.3 mm}
  output.every: 0 us
vary:
  solid.damage.sigma_star.seed: [1, 2, 3, 4, 5, 6, 7, 8]
plot: {x: solid.damage.sigma_star.seed, y: [fracture.location_x, fracture.first_shot]}
