# 4 x 4 m empty square room. C (rho 0.3) is the 3.4 x 3.4 square, area 11.56.
name: square
units: m
outer:
  - [0.0, 0.0]
  - [4.0, 0.0]
  - [4.0, 4.0]
  - [0.0, 4.0]
