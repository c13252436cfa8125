# "A maze-like environment to represent a building or office space" (paper, Fig. 1).
# Approximation rebuilt from the text and caption: the paper publishes no coordinates.
# See maps/README.md.
#
# 20 x 15 m rectilinear office floor, 0.2 m thick walls.
#  - A central east-west corridor, 2.0 m wide (y 6.0 .. 8.0), between two free-standing
#    corridor walls broken by 1.2 m doors (holes 1-7), open at both ends (1.2 m gaps).
#  - South: three rooms (5.8 m deep) split by partitions hanging from the south wall
#    (notches of the outer ring, x 6.5 and 13.3), which stop 1.2 m short of the corridor
#    wall; inside them a free-standing partition, an L-shaped wall and a cabinet block.
#  - North: four rooms split by partitions hanging from the north wall (x 4.9, 9.9,
#    14.9), 1.2 m short of the corridor wall; inside them a partition, a T-shaped wall,
#    a U-shaped wall, and a partition from the east wall making the NE room a U.
# Every gap the robot must pass is >= 1.2 m; free spans between walls are 1.2 .. 3.4 m
# (no point is more than 1.7 m from a wall).
name: maze
units: m
outer:
  - [0.0, 0.0]
  - [6.5, 0.0]       # south partition 1 (notch), x 6.5 .. 6.7, up to y 4.6
  - [6.5, 4.6]
  - [6.7, 4.6]
  - [6.7, 0.0]
  - [13.3, 0.0]      # south partition 2 (notch), x 13.3 .. 13.5, up to y 4.6
  - [13.3, 4.6]
  - [13.5, 4.6]
  - [13.5, 0.0]
  - [20.0, 0.0]
  - [20.0, 11.6]     # east partition (notch), y 11.6 .. 11.8, from x 16.3
  - [16.3, 11.6]
  - [16.3, 11.8]
  - [20.0, 11.8]
  - [20.0, 15.0]
  - [15.1, 15.0]     # north partition 3 (notch), x 14.9 .. 15.1, down to y 9.4
  - [15.1, 9.4]
  - [14.9, 9.4]
  - [14.9, 15.0]
  - [10.1, 15.0]     # north partition 2 (notch), x 9.9 .. 10.1, down to y 9.4
  - [10.1, 9.4]
  - [9.9, 9.4]
  - [9.9, 15.0]
  - [5.1, 15.0]      # north partition 1 (notch), x 4.9 .. 5.1, down to y 9.4
  - [5.1, 9.4]
  - [4.9, 9.4]
  - [4.9, 15.0]
  - [0.0, 15.0]
holes:
  # 1-4: south corridor wall, y 5.8 .. 6.0, doors at x 0-1.2, 4.0-5.2, 9.0-10.2,
  #      14.0-15.2, 18.8-20
  - [[1.2, 5.8], [1.2, 6.0], [4.0, 6.0], [4.0, 5.8]]
  - [[5.2, 5.8], [5.2, 6.0], [9.0, 6.0], [9.0, 5.8]]
  - [[10.2, 5.8], [10.2, 6.0], [14.0, 6.0], [14.0, 5.8]]
  - [[15.2, 5.8], [15.2, 6.0], [18.8, 6.0], [18.8, 5.8]]
  # 5-7: north corridor wall, y 8.0 .. 8.2, doors at x 0-1.2, 6.0-7.2, 12.0-13.2,
  #      18.8-20
  - [[1.2, 8.0], [1.2, 8.2], [6.0, 8.2], [6.0, 8.0]]
  - [[7.2, 8.0], [7.2, 8.2], [12.0, 8.2], [12.0, 8.0]]
  - [[13.2, 8.0], [13.2, 8.2], [18.8, 8.2], [18.8, 8.0]]
  # 8: SW room, free-standing partition x 3.2 .. 3.4, y 1.2 .. 4.6
  - [[3.2, 1.2], [3.2, 4.6], [3.4, 4.6], [3.4, 1.2]]
  # 9: S middle room, L-shaped wall
  - [[8.0, 2.4], [8.0, 4.0], [8.2, 4.0], [8.2, 2.6], [12.0, 2.6], [12.0, 2.4]]
  # 10: SE room, 1.5 x 1.5 cabinet block
  - [[16.2, 2.0], [16.2, 3.5], [17.7, 3.5], [17.7, 2.0]]
  # 11: NW room, free-standing partition y 11.5 .. 11.7, x 1.2 .. 3.7
  - [[1.2, 11.5], [1.2, 11.7], [3.7, 11.7], [3.7, 11.5]]
  # 12: N room 2, T-shaped wall
  - [[7.4, 10.4], [7.4, 12.2], [6.3, 12.2], [6.3, 12.4], [8.7, 12.4], [8.7, 12.2],
     [7.6, 12.2], [7.6, 10.4]]
  # 13: N room 3, U-shaped wall open to the north
  - [[11.3, 10.4], [11.3, 13.0], [11.5, 13.0], [11.5, 10.6], [13.5, 10.6], [13.5, 13.0],
     [13.7, 13.0], [13.7, 10.4]]
