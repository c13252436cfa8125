# A few small maps at two error bounds: seconds to run. Used by the tests and CI.
name: smoke
robot: { radius: 0.3 }
theta_max_deg: [1.0, 3.0]
environments:
  - { name: square, map: ../maps/small/square.yaml }
  - { name: l_shape, map: ../maps/small/l_shape.yaml, theta_max_deg: [2.0, 4.0] }
  - { name: two_rooms, map: ../maps/small/two_rooms_door.yaml }
  - { name: tiny_faces, map: ../maps/small/tiny_faces.yaml, start: [2.075, 0.4] }
output: { dir: ../out/smoke }
