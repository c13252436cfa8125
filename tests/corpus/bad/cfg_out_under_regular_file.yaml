# a valid config whose output.dir lies under this regular file
name: out_under_regular_file
theta_max_deg: [1.0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
output: { dir: cfg_out_under_regular_file.yaml/results }
