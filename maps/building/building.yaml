# A 50 x 30 m office floor, 303 obstacles (maps/tools/make_building.py).
image: building.pgm
mode: trinary
resolution: 0.1
origin: [0, 0, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.25
