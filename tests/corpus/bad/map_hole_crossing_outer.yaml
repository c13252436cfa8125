name: hole_crossing_outer
units: m
outer: [[0, 0], [6, 0], [6, 6], [0, 6]]
holes:
  - [[4, 2], [4, 4], [8, 4], [8, 2]]
