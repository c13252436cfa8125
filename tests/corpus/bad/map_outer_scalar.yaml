name: outer_scalar
outer: 5
