name: theta_too_many
theta_max_deg: { from: 0.5, to: 89, step: 0.000001 }
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
