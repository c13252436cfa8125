# Two 4 x 4 m rooms joined by a 1.0 m wide, 2 m long corridor (y 1.5 .. 2.5).
# 1.0 m > robot diameter 0.6 m: C stays one component (a 0.4 m wide neck in the corridor).
name: wide_passage
units: m
outer:
  - [0.0, 0.0]
  - [4.0, 0.0]
  - [4.0, 1.5]
  - [6.0, 1.5]
  - [6.0, 0.0]
  - [10.0, 0.0]
  - [10.0, 4.0]
  - [6.0, 4.0]
  - [6.0, 2.5]
  - [4.0, 2.5]
  - [4.0, 4.0]
  - [0.0, 4.0]
