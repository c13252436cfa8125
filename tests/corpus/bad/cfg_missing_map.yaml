name: environment_without_map
theta_max_deg: [1.0]
environments:
  - { name: square }
