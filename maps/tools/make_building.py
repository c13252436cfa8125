#!/usr/bin/env python3
"""Purpose: generate maps/building/ (building.pgm + building.yaml, a ROS map_server map):
a 50 x 30 m office floor with a central corridor, ten rooms with 1.2 m doors, desks and
round pillars in the corridor (a few hundred obstacles) on 0.1 m cells. Deterministic (fixed seed). The
memory target of issue 8 plans it at theta_max 0.5 degrees (docs/PERFORMANCE.md).

Usage: python3 maps/tools/make_building.py [OUTDIR]   (default: maps/building)
"""
import os
import random
import sys

CELL = 0.1            # metres per pixel
W, H = 50.0, 30.0     # metres
COLS, ROWS = int(W / CELL), int(H / CELL)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "building")
    os.makedirs(out, exist_ok=True)
    free = [[True] * COLS for _ in range(ROWS)]  # row 0 = y in [0, 0.1) (flipped on output)
    obstacles = 0

    def box(x0, y0, x1, y1):  # metres, obstacle where the cell centre is inside
        c0, c1 = int(round(x0 / CELL)), int(round(x1 / CELL))
        r0, r1 = int(round(y0 / CELL)), int(round(y1 / CELL))
        for r in range(max(r0, 0), min(r1, ROWS)):
            for c in range(max(c0, 0), min(c1, COLS)):
                free[r][c] = False

    def disk(cx, cy, radius):
        for r in range(int((cy - radius) / CELL) - 1, int((cy + radius) / CELL) + 2):
            for c in range(int((cx - radius) / CELL) - 1, int((cx + radius) / CELL) + 2):
                x, y = (c + 0.5) * CELL, (r + 0.5) * CELL
                if 0 <= r < ROWS and 0 <= c < COLS and (x - cx) ** 2 + (y - cy) ** 2 <= radius ** 2:
                    free[r][c] = False

    t = 0.2  # wall thickness
    box(0, 0, W, t); box(0, H - t, W, H); box(0, 0, t, H); box(W - t, 0, W, H)
    corridor_lo, corridor_hi = 13.5, 16.5
    rng = random.Random(8)
    for side, (y0, y1) in enumerate([(t, corridor_lo), (corridor_hi, H - t)]):
        # corridor-side wall with one door per room
        wall_y = corridor_lo if side == 0 else corridor_hi
        for k in range(5):
            x0, x1 = k * 10.0, (k + 1) * 10.0
            door = x0 + 4.0
            box(x0, wall_y - t / 2, door, wall_y + t / 2)
            box(door + 1.2, wall_y - t / 2, x1, wall_y + t / 2)
            if k > 0:
                box(x0 - t / 2, y0, x0 + t / 2, y1)  # partition between rooms
            # desks: 1.0 x 0.6 m on a 1.8 x 1.6 m pitch, some missing, jittered
            for i in range(5):
                for j in range(7):
                    if rng.random() < 0.15:
                        continue
                    dx = x0 + 0.9 + i * 1.8 + rng.uniform(-0.1, 0.1)
                    dy = y0 + 1.0 + j * 1.6 + rng.uniform(-0.1, 0.1)
                    if dy + 0.6 > y1 - 0.9 or dx + 1.0 > x1 - 0.7:
                        continue
                    box(dx, dy, dx + 1.0, dy + 0.6)
                    obstacles += 1
    for k in range(12):  # pillars along the corridor
        disk(2.0 + k * 4.2, (corridor_lo + corridor_hi) / 2, 0.2)
        obstacles += 1

    with open(os.path.join(out, "building.pgm"), "wb") as f:
        f.write(b"P5\n# surecover maps/tools/make_building.py\n%d %d\n255\n" % (COLS, ROWS))
        for r in reversed(range(ROWS)):  # image row 0 is the top (largest y)
            f.write(bytes(254 if v else 0 for v in free[r]))
    with open(os.path.join(out, "building.yaml"), "w") as f:
        f.write("# A 50 x 30 m office floor, %d obstacles (maps/tools/make_building.py).\n" % obstacles)
        f.write("image: building.pgm\nmode: trinary\nresolution: %g\norigin: [0, 0, 0]\n" % CELL)
        f.write("negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n")
    print("%s: %d x %d cells, %d obstacles" % (out, COLS, ROWS, obstacles))


if __name__ == "__main__":
    main()
