name: animations_format_avi
theta_max_deg: [1.0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
output:
  animations: { format: avi }
