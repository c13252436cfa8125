name: duplicate
theta_max_deg: [1.0]
theta_max_deg: [2.0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
