name: nan
outer: [[0, 0], [4, 0], [4, .nan], [0, 4]]
