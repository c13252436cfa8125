# INVALID: one coordinate is NaN (YAML .nan).
name: nan_coordinate
units: m
outer:
  - [0.0, 0.0]
  - [4.0, .nan]
  - [4.0, 4.0]
  - [0.0, 4.0]
