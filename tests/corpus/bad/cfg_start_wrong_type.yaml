name: start_wrong_type
theta_max_deg: [1.0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml, start: [0.3, 1.0, 0] }
