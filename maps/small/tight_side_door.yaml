# Two 1.95 x 1.95 m rooms, one above the other, joined by a door 0.65 m wide in a 0.65 m
# thick wall, right beside the rooms' common left wall (x = 0): the layout of the side doors
# of Moving AI's room-32-32-4 at 0.65 m cells (maps/real/movingai). For the 0.3 m robot C's
# neck through the door is 0.05 m wide and 0.65 m long, and its left side continues the
# left wall's face: the robot passes by sliding along that wall. The start is in the lower
# room, on its bottom wall.
name: tight_side_door
units: m
outer:
  - [0.0, 0.0]
  - [1.95, 0.0]
  - [1.95, 1.95]
  - [0.65, 1.95]
  - [0.65, 2.6]
  - [1.95, 2.6]
  - [1.95, 4.55]
  - [0.0, 4.55]
start: [1.2, 0.3]
