# Results for bench/render_bench.cpp: the largest map (maps/open.yaml, 30 x 25.5 m) at the
# paper's nine error bounds. Planned once (about 35 s on 2 cores), then reused (--resume).
name: render_bench
robot: { radius: 0.3 }
theta_max_deg: { from: 0.5, to: 4.5, step: 0.5 }
environments:
  - { name: open, map: ../maps/open.yaml }
