name: unclosed
units: m
outer: [[0, 0], [4, 0], [4, 4], [0, 4]
