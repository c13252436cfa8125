# 6 x 4 m room with a square hole turned 45 degrees (a diamond, side 2.12 m) whose bottom
# corner (3, 0) lies on the bottom wall, in the middle of the outer edge (0,0)-(6,0).
# The hole touches the outer ring at exactly ONE point: a valid OGC / Boost.Geometry /
# shapely polygon (shapely is_valid: True). The robot cannot pass between the diamond and
# the bottom wall, so C is one U-shaped component around the top of the diamond.
name: hole_touching_wall
units: m
outer:
  - [0.0, 0.0]
  - [6.0, 0.0]
  - [6.0, 4.0]
  - [0.0, 4.0]
holes:
  - [[3.0, 0.0], [1.5, 1.5], [3.0, 3.0], [4.5, 1.5]]
