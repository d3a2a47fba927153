# Mesh sensitivity of the validation case (physics.md 4): solid h = 0.03, 0.06, 0.12 mm.
name: mesh_sensitivity
base: ../validation.yaml
set: {output.every: 0 us}
vary:
  solid.h: [0.03 mm, 0.06 mm, 0.12 mm]
plot: {x: solid.h, y: [fracture.location_x, damage.D_avg]}
