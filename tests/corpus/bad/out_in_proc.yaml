# a valid map: the case is its output directory, in /proc, where even root cannot create files
name: square
units: m
outer: [[0, 0], [4, 0], [4, 4], [0, 4]]
