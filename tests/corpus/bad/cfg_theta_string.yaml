name: theta_string
theta_max_deg: [one degree]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
