name: animations_fps_zero
theta_max_deg: [1.0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
output:
  animations: { format: mp4, fps: 0 }
