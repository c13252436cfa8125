# every point on one line: no area
name: zero_area
units: m
outer: [[0, 0], [2, 0], [4, 0], [6, 0]]
