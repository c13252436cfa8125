name: theta_zero
theta_max_deg: [0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
