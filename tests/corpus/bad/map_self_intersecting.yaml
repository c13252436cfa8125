# bow tie: the outer ring crosses itself (lobes unequal, so the signed area is not 0)
name: bow_tie
units: m
outer: [[0, 0], [4, 2], [4, 0], [0, 3]]
