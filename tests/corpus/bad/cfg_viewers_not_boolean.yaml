name: viewers_maybe
theta_max_deg: [1.0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
output: { viewers: maybe }
