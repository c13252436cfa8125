name: inf
outer: [[0, 0], [.inf, 0], [4, 4], [0, 4]]
