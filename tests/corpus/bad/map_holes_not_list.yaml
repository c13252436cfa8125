name: holes_mapping
outer: [[0, 0], [10, 0], [10, 10], [0, 10]]
holes: {first: [[4, 4], [4, 6], [6, 6], [6, 4]]}
