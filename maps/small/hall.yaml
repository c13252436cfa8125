# 14 x 10 m hall with a 1 x 1 m pillar: an open floor crossed by rays up to 17 m long,
# where the slivers between nearly equal headings add up (tests/planner/route_test.cpp).
name: hall
units: m
outer:
  - [0.0, 0.0]
  - [14.0, 0.0]
  - [14.0, 10.0]
  - [0.0, 10.0]
holes:
  - [[4.0, 4.0], [4.0, 5.0], [5.0, 5.0], [5.0, 4.0]]
