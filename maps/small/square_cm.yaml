# The 4 x 4 m square of square.yaml written in centimetres (tests `units`).
# The ring is closed (first point repeated at the end) and clockwise.
name: square_cm
units: cm
outer:
  - [0, 0]
  - [0, 400]
  - [400, 400]
  - [400, 0]
  - [0, 0]
