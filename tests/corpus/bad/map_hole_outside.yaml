name: hole_outside
units: m
outer: [[0, 0], [6, 0], [6, 6], [0, 6]]
holes:
  - [[10, 10], [10, 12], [12, 12], [12, 10]]
