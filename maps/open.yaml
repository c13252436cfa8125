# "A large, mostly empty environment to illustrate points far from any edge" (paper,
# Fig. 8: "an environment with a relatively large open middle"). Approximation rebuilt
# from the text and caption: the paper publishes no coordinates. See maps/README.md.
#
# 30 x 24 m hall. Boundary features, all kept near the corners so that they do not eat
# into the middle: a rectangular wall notch on the bottom wall (2.5 wide, 1 deep), a
# wedge-shaped notch on the left wall (1.5 deep), a chamfered top-right corner, an
# alcove out of the top wall (4 x 1.5 m). Two small pillars, 2 m from the walls.
# The points farther than 10 m from every wall fill the middle block
# [10, 20] x [10, 14] (about 40 m^2, 5.6 % of the hall; the centre (15, 12) is 12 m
# away); 38 % of the hall is farther than 5 m.
name: open
units: m
outer:
  - [0.0, 0.0]
  - [3.0, 0.0]
  - [3.0, 1.0]       # bottom wall notch
  - [5.5, 1.0]
  - [5.5, 0.0]
  - [30.0, 0.0]
  - [30.0, 21.0]
  - [27.0, 24.0]     # chamfered corner
  - [18.0, 24.0]
  - [18.0, 25.5]     # alcove out of the top wall
  - [14.0, 25.5]
  - [14.0, 24.0]
  - [0.0, 24.0]
  - [0.0, 6.0]
  - [1.5, 4.5]       # wedge notch on the left wall
  - [0.0, 3.0]
holes:
  - [[27.0, 2.0], [27.0, 3.0], [28.0, 3.0], [28.0, 2.0]]     # pillar 1.0 x 1.0
  - [[2.0, 21.0], [2.0, 21.6], [2.6, 21.6], [2.6, 21.0]]     # pillar 0.6 x 0.6
