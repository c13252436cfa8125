name: first
theta_max_deg: [1.0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
---
name: second
