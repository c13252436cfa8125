name: environment_name_slash
theta_max_deg: [1.0]
environments:
  - { name: ../escape, map: ../../../maps/small/square.yaml }
