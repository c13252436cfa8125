name: theta_above_ninety
theta_max_deg: [1.0]
environments:
  - name: square
    map: ../../../maps/small/square.yaml
    theta_max_deg: [120]
