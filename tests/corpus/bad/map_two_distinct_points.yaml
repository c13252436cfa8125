name: two_points
outer: [[0, 0], [4, 0], [0, 0]]
