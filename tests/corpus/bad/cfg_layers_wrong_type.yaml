name: layers_wrong_type
theta_max_deg: [1.0]
layers: [[3, 2], [2, one]]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
