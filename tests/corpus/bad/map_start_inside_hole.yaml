name: start_in_hole
units: m
outer: [[0, 0], [10, 0], [10, 10], [0, 10]]
holes:
  - [[3, 3], [3, 7], [7, 7], [7, 3]]
start: [5, 5]
