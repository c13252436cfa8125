# Two 4 x 4 m rooms joined by a 0.5 m wide, 2 m long corridor (y 1.75 .. 2.25).
# 0.5 m < robot diameter 0.6 m: C splits into two components (one per room).
name: narrow_passage
units: m
outer:
  - [0.0, 0.0]
  - [4.0, 0.0]
  - [4.0, 1.75]
  - [6.0, 1.75]
  - [6.0, 0.0]
  - [10.0, 0.0]
  - [10.0, 4.0]
  - [6.0, 4.0]
  - [6.0, 2.25]
  - [4.0, 2.25]
  - [4.0, 4.0]
  - [0.0, 4.0]
