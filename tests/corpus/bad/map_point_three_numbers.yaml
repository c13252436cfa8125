name: three_numbers
outer: [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]]
