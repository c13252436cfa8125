name: out_of_range
outer: [[0, 0], [1e400, 0], [4, 4], [0, 4]]
