# INVALID: the hole lies entirely outside the 4 x 4 m outer ring.
name: hole_outside
units: m
outer:
  - [0.0, 0.0]
  - [4.0, 0.0]
  - [4.0, 4.0]
  - [0.0, 4.0]
holes:
  - [[5.0, 5.0], [5.0, 6.0], [6.0, 6.0], [6.0, 5.0]]
