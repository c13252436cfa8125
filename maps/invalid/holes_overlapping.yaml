# INVALID: the two holes overlap (square [4,5] x [4,5] is in both).
name: holes_overlapping
units: m
outer:
  - [0.0, 0.0]
  - [10.0, 0.0]
  - [10.0, 10.0]
  - [0.0, 10.0]
holes:
  - [[2.0, 2.0], [2.0, 5.0], [5.0, 5.0], [5.0, 2.0]]
  - [[4.0, 4.0], [4.0, 7.0], [7.0, 7.0], [7.0, 4.0]]
