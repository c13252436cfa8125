name: no_theta
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
