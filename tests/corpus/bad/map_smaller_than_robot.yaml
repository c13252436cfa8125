# 0.4 x 0.4 m: a robot of radius 0.3 m does not fit
name: tiny
units: m
outer: [[0, 0], [0.4, 0], [0.4, 0.4], [0, 0.4]]
