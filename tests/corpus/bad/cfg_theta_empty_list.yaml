name: theta_empty
theta_max_deg: []
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
