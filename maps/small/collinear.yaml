# 5 x 3 m rectangle whose ring has redundant points: two extra collinear points on the
# bottom edge, one on the top edge, and (5, 3) repeated consecutively.
# Geometrically identical to the plain rectangle (4 corners, area 15).
name: collinear
units: m
outer:
  - [0.0, 0.0]
  - [2.0, 0.0]     # collinear, bottom edge
  - [3.5, 0.0]     # collinear, bottom edge
  - [5.0, 0.0]
  - [5.0, 3.0]
  - [5.0, 3.0]     # duplicated consecutive point
  - [2.5, 3.0]     # collinear, top edge
  - [0.0, 3.0]
