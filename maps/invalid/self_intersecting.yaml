# INVALID: bow tie, the outer ring crosses itself at (2.4, 1.2).
# The two lobes are unequal (areas 3.6 and 1.6), so the ring's signed area is not zero:
# Boost.Geometry 1.74 then reports the self-intersection (for a symmetric bow tie,
# signed area 0, it reports "wrong orientation" instead).
name: self_intersecting
units: m
outer:
  - [0.0, 0.0]
  - [4.0, 2.0]
  - [4.0, 0.0]
  - [0.0, 3.0]
