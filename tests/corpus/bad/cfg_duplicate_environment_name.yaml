name: duplicate_environment
theta_max_deg: [1.0]
environments:
  - { name: room, map: ../../../maps/small/square.yaml }
  - { name: room, map: ../../../maps/small/l_shape.yaml }
