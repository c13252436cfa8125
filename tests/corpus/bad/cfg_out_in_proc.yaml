# a valid config, run with --out in /proc, where even root cannot create files
name: out_in_proc
theta_max_deg: [1.0]
environments:
  - { name: square, map: ../../../maps/small/square.yaml }
