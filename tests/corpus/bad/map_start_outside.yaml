name: start_outside
units: m
outer: [[0, 0], [4, 0], [4, 4], [0, 4]]
start: [-5, 1]
