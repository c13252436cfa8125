name: theta_ninety
theta_max_deg: [45, 90]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
