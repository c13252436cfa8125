# INVALID: the outer ring has three entries but only two distinct points
# (fewer than 3 distinct points).
name: two_points
units: m
outer:
  - [0.0, 0.0]
  - [4.0, 0.0]
  - [4.0, 0.0]
