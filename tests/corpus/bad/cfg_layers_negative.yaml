name: layers_negative
theta_max_deg: [1.0]
layers: [[3, 2], [-1, 0.5]]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
