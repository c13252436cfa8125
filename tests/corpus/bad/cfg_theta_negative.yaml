name: theta_negative
theta_max_deg: [1.0, -0.5]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
