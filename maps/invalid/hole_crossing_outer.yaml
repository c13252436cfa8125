# INVALID: the hole [3,5] x [1,3] crosses the outer ring's right edge x = 4.
name: hole_crossing_outer
units: m
outer:
  - [0.0, 0.0]
  - [4.0, 0.0]
  - [4.0, 4.0]
  - [0.0, 4.0]
holes:
  - [[3.0, 1.0], [3.0, 3.0], [5.0, 3.0], [5.0, 1.0]]
