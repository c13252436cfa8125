# a valid map: the case is its output directory, given under this regular file
name: square
units: m
outer: [[0, 0], [4, 0], [4, 4], [0, 4]]
