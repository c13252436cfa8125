name: theta_step_zero
theta_max_deg: { from: 0.5, to: 4.5, step: 0 }
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
