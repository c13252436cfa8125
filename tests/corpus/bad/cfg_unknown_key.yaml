name: typo
theta_max_deg: [1.0]
robots: { radius: 0.3 }
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
