name: coordinate_string
outer: [[0, 0], [4, 0], [4, four], [0, 4]]
