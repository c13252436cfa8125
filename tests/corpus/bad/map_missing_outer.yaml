name: no_outer
units: m
holes:
  - [[1, 1], [1, 2], [2, 2], [2, 1]]
