name: theta_range_to_ninety
theta_max_deg: { from: 30, to: 90, step: 30 }
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
