# 0.5 x 5 m room: narrower than the robot's 0.6 m diameter, so C is empty.
name: too_narrow
units: m
outer:
  - [0.0, 0.0]
  - [0.5, 0.0]
  - [0.5, 5.0]
  - [0.0, 5.0]
