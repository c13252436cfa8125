name: unclosed
theta_max_deg: [1.0, 2.0
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
