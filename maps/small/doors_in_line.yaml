# Three 1.95 x 1.95 m rooms in a column, joined by two doors 0.65 m wide in 0.65 m thick
# walls, both beside the common left wall (x = 0): tight_side_door.yaml with a second door
# in line with the first, as on Moving AI's room-32-32-4 at 0.65 m cells. For the 0.3 m
# robot each door is a neck of C 0.05 m wide and 0.65 m long. A known limit of nodes on
# faces (docs/PLANNER.md): from the top room, rays sliding through the first door cross the
# middle room and split between the second door's jamb and the room beyond it. The start
# is in the top room, on its top wall.
name: doors_in_line
units: m
outer:
  - [0.0, 0.0]
  - [1.95, 0.0]
  - [1.95, 1.95]
  - [0.65, 1.95]
  - [0.65, 2.6]
  - [1.95, 2.6]
  - [1.95, 4.55]
  - [0.65, 4.55]
  - [0.65, 5.2]
  - [1.95, 5.2]
  - [1.95, 7.15]
  - [0.0, 7.15]
start: [1.2, 6.85]
