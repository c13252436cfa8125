name: radius_zero
robot: { radius: 0 }
theta_max_deg: [1.0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
