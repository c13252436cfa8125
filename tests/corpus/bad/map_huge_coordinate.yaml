# finite but absurd: squares of these overflow to infinity
name: huge
outer: [[0, 0], [1e300, 0], [1e300, 1e300], [0, 1e300]]
