# 10 x 10 m room with a centred 4 x 4 m hole.
# C area with rho 0.3: 9.4^2 - (4^2 + 4*4*0.3 + pi*0.3^2) = 67.27726 (analytic).
name: room_with_hole
units: m
outer:
  - [0.0, 0.0]
  - [10.0, 0.0]
  - [10.0, 10.0]
  - [0.0, 10.0]
holes:
  - [[3.0, 3.0], [3.0, 7.0], [7.0, 7.0], [7.0, 3.0]]
