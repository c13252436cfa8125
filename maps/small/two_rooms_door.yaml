# Two 3 x 3 m rooms separated by a 0.2 m thick partition (x 3.0 .. 3.2) with a 1.2 m door
# (y 0.9 .. 2.1). The partition halves are notches of the outer ring.
# C is one component; its neck through the door is 1.2 - 2*0.3 = 0.6 m wide.
name: two_rooms_door
units: m
outer:
  - [0.0, 0.0]
  - [3.0, 0.0]
  - [3.0, 0.9]
  - [3.2, 0.9]
  - [3.2, 0.0]
  - [6.2, 0.0]
  - [6.2, 3.0]
  - [3.2, 3.0]
  - [3.2, 2.1]
  - [3.0, 2.1]
  - [3.0, 3.0]
  - [0.0, 3.0]
