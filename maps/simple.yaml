# "A simple environment with two large holes separating the convex vertices of the
# environment" (paper, Fig. 7). Approximation rebuilt from the caption: the paper
# publishes no coordinates. See maps/README.md.
#
# 13 x 8 m room, two large rectangular holes. Corridors between holes and walls:
#   left 1.5, between the holes 2.0, right 1.5;
#   hole 1 (4.0 x 4.0): 2.0 above and below; hole 2 (4.0 x 4.4): 1.8 above and below.
# The robot begins in the lower-left corner (start below).
name: simple
units: m
outer:
  - [0.0, 0.0]
  - [13.0, 0.0]
  - [13.0, 8.0]
  - [0.0, 8.0]
holes:
  - [[1.5, 2.0], [1.5, 6.0], [5.5, 6.0], [5.5, 2.0]]      # hole 1, 4.0 x 4.0
  - [[7.5, 1.8], [7.5, 6.2], [11.5, 6.2], [11.5, 1.8]]    # hole 2, 4.0 x 4.4
# Robot centre touching the bottom wall (distance rho = 0.3 from y = 0), 1.0 m from the
# left wall, 1.7 m below hole 1: on the boundary of C, in the lower-left corner.
start: [1.0, 0.3]
