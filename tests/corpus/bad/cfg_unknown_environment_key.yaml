name: typo_in_environment
theta_max_deg: [1.0]
environments:
  - name: square
    map: ../../../maps/small/square.yaml
    theta: [2.0]
