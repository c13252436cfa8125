name: start_nan
theta_max_deg: [1.0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml, start: [.nan, 1.0] }
