name: start_scalar
outer: [[0, 0], [4, 0], [4, 4], [0, 4]]
start: corner
