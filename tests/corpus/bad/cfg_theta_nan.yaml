name: theta_nan
theta_max_deg: [.nan]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
