# the middle of the room: not touching any wall, so not on the boundary of C
name: start_in_the_open
units: m
outer: [[0, 0], [4, 0], [4, 4], [0, 4]]
start: [2, 2]
