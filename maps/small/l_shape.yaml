# 6 x 6 m room with the 3 x 3 m top-right corner removed: one reflex vertex at (3, 3).
name: l_shape
units: m
outer:
  - [0.0, 0.0]
  - [6.0, 0.0]
  - [6.0, 3.0]
  - [3.0, 3.0]
  - [3.0, 6.0]
  - [0.0, 6.0]
